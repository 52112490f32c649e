<?xml version="1.0" encoding="UTF-8"?>
<!-- windpitch on a network the project makes itself (tests/integration/
     netns_test.py: one network namespace per host, joined by a bridge in a
     namespace of its own). Only UDPv4: the shared-memory transport is off, as
     it would carry traffic between namespaces of one machine past the
     network under test. Discovery by multicast on that network, which is
     the namespaces' only one besides their own loopback. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>windpitch_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="windpitch_netns" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>windpitch_udp</transport_id>
        </userTransports>
      </rtps>
    </participant>
    <data_writer profile_name="windpitch_writer" is_default_profile="true">
      <qos><data_sharing><kind>OFF</kind></data_sharing></qos>
    </data_writer>
    <data_reader profile_name="windpitch_reader" is_default_profile="true">
      <qos><data_sharing><kind>OFF</kind></data_sharing></qos>
    </data_reader>
  </profiles>
</dds>

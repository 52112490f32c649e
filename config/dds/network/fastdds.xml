<?xml version="1.0" encoding="UTF-8"?>
<!-- windpitch on a network the project makes itself: the network namespaces
     of tests/integration/netns_test.py, or the compose network of
     docker/docker-compose.yml. Only UDPv4: shared memory is off, as it
     would carry traffic between namespaces of one machine past the network
     under test, and between containers it needs shared IPC. Discovery by
     multicast on that network, the only one besides loopback there. -->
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

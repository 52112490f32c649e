<?xml version="1.0" encoding="UTF-8"?>
<!-- windpitch default for Fast DDS 2.9: all traffic on loopback.
     Loaded through FASTRTPS_DEFAULT_PROFILES_FILE; windpitch sets that
     variable to this file unless you set it yourself.
     - the builtin transports are off: only UDPv4 restricted to 127.0.0.1,
       with every locator given explicitly as 127.0.0.1. (Fast DDS's
       shared-memory transport is left out: with a loopback-only UDP
       whitelist, Fast DDS 2.9 then announces shared-memory locators only,
       which Cyclone peers cannot use.)
     - no multicast: discovery goes by unicast to 127.0.0.1, to the ports of
       participant ids 0 to 31 (Cyclone peers use the same port formula);
     - data-sharing off, so every endpoint behaves the same whatever its
       peer's vendor.
     Topic QoS (reliability, history, deadline, ...) is set by windpitch per
     topic in code (bus/src/topic_qos.cpp), on top of these profiles. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>windpitch_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="windpitch_loopback" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>windpitch_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <data_writer profile_name="windpitch_writer" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="windpitch_reader" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>

<?xml version="1.0" encoding="UTF-8"?>
<!-- windpitch default for Cyclone DDS 0.10: all traffic on loopback.
     Loaded through CYCLONEDDS_URI; windpitch sets that variable to this file
     unless you set it yourself.
     - the loopback interface only; loopback has no multicast, so none is
       used, and discovery goes by unicast to 127.0.0.1;
     - each participant takes the next free participant index (port), and
       peers are probed at indices 0 to 31, as Fast DDS's profile does. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>

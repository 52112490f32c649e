<?xml version="1.0" encoding="UTF-8"?>
<!-- windpitch on a network the project makes itself (tests/integration/
     netns_test.py): the namespace's network interface, named wp0 in every
     host, with multicast discovery on it. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="wp0"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>

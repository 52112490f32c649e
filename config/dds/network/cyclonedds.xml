<?xml version="1.0" encoding="UTF-8"?>
<!-- windpitch on a network the project makes itself: the network namespaces
     of tests/integration/netns_test.py, or the compose network of
     docker/docker-compose.yml. The one interface that is not loopback (wp0
     in a namespace, eth0 in a container), with multicast discovery on it. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>

<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for ildvs across a real network: an operator laptop watching a robot PC, or perception
  on a separate camera computer. Select it with `cyclone_config: cyclonedds-network.xml` in config/dds.yaml.
  Before using it:
  - set NetworkInterface name to the interface of the robot's network (`ip -br addr`); never let DDS choose, it may
    pick a plant or Wi-Fi interface;
  - keep the robot network separate from the office network: DDS has no authentication here (no DDS Security);
  - multicast discovery is on; where switches drop multicast, set AllowMulticast to false and list every host in
    Peers (as the loopback file does with 127.0.0.1);
  - every host must use the same domain_id (config/dds.yaml).
-->
<CycloneDDS xmlns="https://cdds.io/config" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <!-- unicast peers in addition to multicast discovery, e.g. the robot PC from the operator's laptop:
      <Peers>
        <Peer address="192.168.10.2"/>
      </Peers>
      -->
    </Discovery>
    <SharedMemory>
      <Enable>false</Enable>
    </SharedMemory>
  </Domain>
</CycloneDDS>

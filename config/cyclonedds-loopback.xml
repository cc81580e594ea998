<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS configuration for ildvs, the default: everything stays on this host (loopback only), so a robot PC
  never talks DDS to the plant network by accident. Facts measured with Cyclone 0.10.2 (docs/design.md §4.1):
  - with multicast off, loopback discovery needs unicast peers and automatic participant indices, or it fails;
  - the shared-memory transport (iceoryx) is compiled into Debian's build but blocks participant creation when
    RouDi is not running: keep it off.
  The domain id is not set here (Id="any"): it comes from config/dds.yaml (domain_id) so one file says it.
  For a real network see cyclonedds-network.xml and docs/dds.md.
-->
<CycloneDDS xmlns="https://cdds.io/config" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- at most this many participants per domain on the host; each ildvs process or tool uses one -->
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <SharedMemory>
      <Enable>false</Enable>
    </SharedMemory>
  </Domain>
</CycloneDDS>

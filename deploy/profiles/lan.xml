<?xml version="1.0" encoding="UTF-8"?>
<!--
  mocam DDS profile "lan": robots on several hosts of one LAN segment (one broadcast domain).

  * Discovery: SIMPLE with the standard multicast announcements (239.255.0.1), which reach every
    host of the segment with no address list to maintain.
  * Transports: UDPv4 and shared memory (same-host peers), builtin transports off. The UDPv4
    descriptor has no interfaceWhiteList here ON PURPOSE: common/dds/participant.cc refuses to
    use this profile without ParticipantOptions::interface (or MOCAM_DDS_INTERFACE) and sets the
    whitelist to that interface's IPv4 address, so traffic leaves on that interface only.
  * Participant lease 3 s, announced every 1 s (see local.xml).

  Never use this profile on a machine whose named interface must not carry DDS traffic.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mocam.lan.udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>mocam.lan.shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="mocam.lan">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>mocam.lan.shm</transport_id>
          <transport_id>mocam.lan.udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
          <mutation_tries>200</mutation_tries>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>

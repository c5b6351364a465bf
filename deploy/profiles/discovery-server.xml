<?xml version="1.0" encoding="UTF-8"?>
<!--
  mocam DDS profile "discovery-server": participants are CLIENTs of a Fast DDS discovery server
  (for routed networks where multicast does not pass, or many participants).

  * The server list is NOT in this file: common/dds/participant.cc fills it from
    ParticipantOptions::discovery_server (or MOCAM_DISCOVERY_SERVER, else ROS_DISCOVERY_SERVER),
    written "HOST:PORT[;HOST:PORT...]"; the i-th entry is the server started with `-i i`
    (its GUID prefix 44.53.<i>.5f.45.50.52.4f.53.49.4d.41, as with ROS_DISCOVERY_SERVER).
  * Transports: UDPv4 and shared memory, builtin transports off. participant.cc whitelists the
    interface named by ParticipantOptions::interface; without one and with every server on
    127.0.0.1 it whitelists the loopback, which keeps a single-host test confined.
  * Participant lease 3 s, announced every 1 s (see local.xml).

  Start a server confined to this host with the profile below:
    fast-discovery-server -x deploy/profiles/discovery-server.xml@mocam.discovery_server.host -i 0
  (it listens on 127.0.0.1:11811). For a LAN server, `fastdds discovery -i 0 -l ADDRESS -p PORT`
  needs a profile whitelisting ADDRESS as well (-x): without one, Fast DDS 2.9.1's server used
  every interface plus shared memory, and across network namespaces no client ever matched
  (docs/TESTBED.md; deploy/netns/run_across.sh writes such a profile).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mocam.ds.udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>mocam.ds.shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>mocam.ds.host.udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="mocam.discovery_server">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>mocam.ds.shm</transport_id>
          <transport_id>mocam.ds.udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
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

    <!-- A discovery server listening on 127.0.0.1:11811 only (id 0), for single-host runs. -->
    <participant profile_name="mocam.discovery_server.host">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>mocam.ds.host.udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration>
              <sec>3</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
                <port>11811</port>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>

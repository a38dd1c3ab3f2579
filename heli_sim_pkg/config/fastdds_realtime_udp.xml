<?xml version="1.0" encoding="UTF-8" ?>
<!-- The realtime graph's DDS transport (heli_sim_pkg.run.experiment.realtime_transport_env; issue 29,
     docs/graph.md, "Realtime transport"): UDPv4 on the loopback interface only, no shared memory.
     Fast DDS's shared-memory ports are guarded by interprocess mutexes that every sender to a
     participant shares; a process at the normal priority (`ros2 node list`, `ros2 topic echo`)
     holding one while the graph's SCHED_FIFO threads fill both cores kept the simulator's state
     from the flight computer for 0.15-0.34 s (priority inversion across processes), and the
     watchdog ended the run. A socket has no lock in user space that another process can hold.
     Discovery stays on this machine (unicast to 127.0.0.1 for participant ids 0-31, multicast only
     on lo); a ros2 CLI with its default transports (shared memory and UDP) still sees the graph
     over UDP. -->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>heli_realtime_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="heli_realtime_udp_loopback" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>heli_realtime_udp_loopback</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>

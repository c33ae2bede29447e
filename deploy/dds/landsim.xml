<?xml version="1.0" encoding="UTF-8" ?>
<!-- The project's default Fast DDS profile (docs/architecture.md "Runs, QoS, discovery"; docs/architecture.md "Discovery"):
     every participant on shared memory and UDP on 127.0.0.1 only, unicast discovery with 127.0.0.1 as the
     initial peer; no DDS packet leaves loopback. QoS of the lockstep topics below; libs/dds loads this file
     (LANDSIM_DDS_PROFILE overrides the path), so QoS is tuned here without recompiling. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>landsim_shm</transport_id>
        <type>SHM</type>
        <!-- room for a window of every vehicle's samples in a port's queue (lost SHM packets wait for a heartbeat) -->
        <segment_size>4194304</segment_size>
        <port_queue_capacity>8192</port_queue_capacity>
        <!-- a port whose listener died is reopened with a health check that waits this long on the sending thread
             (the event thread: announcements, lease checks); 1000 ms by default stalled every process when one died
             (docs/runtime.md "Behaviour under trouble"). Live idle listeners prove themselves every third of it. -->
        <healthy_check_timeout_ms>250</healthy_check_timeout_ms>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>landsim_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <!-- a run has up to about a dozen participants (services + external consumers) -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="landsim" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>landsim_shm</transport_id>
          <transport_id>landsim_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <!-- liveness (docs/topic-contract.md "Ownership and liveness"): a participant that sends nothing for 1.5 s (stopped, hung,
               crashed, unreachable) is dropped by every other; it announces itself every 100 ms when idle. Shorter
               leases dropped live processes on a machine loaded 20 times over its cores. -->
          <discovery_config>
            <leaseDuration><sec>1</sec><nanosec>500000000</nanosec></leaseDuration>
            <leaseAnnouncement><nanosec>100000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Lockstep data (states, controls, air data, ship): reliable, every sample kept until acknowledged. No data
         sharing: Fast DDS's automatic data sharing gave each writer of a plain type (ShipState, AirData) a pool of
         max_samples slots in /dev/shm that every reader maps and walks through, one slot a sample — the recorder's
         resident memory grew 40 MB over a 1200 s run, the ship's was 130 MB (docs/runtime.md). No liveliness lease
         of their own (the default, infinite): a reader asserted its writer's lease at every sample, a wake-up of
         the middleware's event thread a sample, in every process (issue 14, docs/performance.md "Where a frame's time
         goes"); a process that stops is found by its participant's lease of 1.5 s. A write to a full history
         (unacknowledged samples of a lagging reader) blocks 20 ms, then libs/dds tries again, for a minute; in a
         turn on arrival it keeps the sample for its service's own thread instead (the middleware's thread must
         go back to take the acknowledgements: docs/performance.md "Turns on arrival"). Resource limits (docs/runtime.md
         "What a run can hold"): the per-vehicle topics one instance a vehicle, up to 1024 (`landsim run` refuses a
         larger world before anything starts); the batches are unkeyed, one instance of up to 5000 samples in flight
         (a writer with more than 64 vehicles sends several a turn). Fast DDS allocates as samples come, not to these
         bounds. -->
    <data_writer profile_name="step">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>5120000</max_samples><max_instances>1024</max_instances><max_samples_per_instance>5000</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>20000000</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="step">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>5120000</max_samples><max_instances>1024</max_instances><max_samples_per_instance>5000</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- Configuration and run-level messages (grants, events, run configuration, summary): reliable, kept for
         participants that join late. The keyed ones (vehicle_end, summary, event) one instance a vehicle and the
         run's own events (vehicle 0): 1025, for the step topics' 1024 vehicles, each keeping its last 100. Fast DDS's
         default of 10 instances stalled every distributed run of more than ten vehicles (issue 37). -->
    <data_writer profile_name="config">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos><max_samples>102500</max_samples><max_instances>1025</max_instances><max_samples_per_instance>100</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="config">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
        <resourceLimitsQos><max_samples>102500</max_samples><max_instances>1025</max_instances><max_samples_per_instance>100</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
    <!-- The services' logs of a run over hosts (docs/deployment.md "Logs"): reliable and whole, kept for an
         orchestrator that matches late. One instance a host's service and one for the host itself: 256 (up to 28 hosts
         of every service); a transient-local writer keeps every sample it wrote, 10000 of up to 4 KiB a service. -->
    <data_writer profile_name="log">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>2560000</max_samples><max_instances>256</max_instances><max_samples_per_instance>10000</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="log">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>2560000</max_samples><max_instances>256</max_instances><max_samples_per_instance>10000</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
    <!-- `landsim echo` (docs/topic-contract.md "Watching a run"): best effort, volatile, the last 256 samples of an
         instance (of every vehicle, as the run's own readers): no writer waits for it, so a consumer that stalls never
         slows or stops the run. -->
    <data_reader profile_name="echo">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
        <resourceLimitsQos><max_samples>262400</max_samples><max_instances>1025</max_instances><max_samples_per_instance>256</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- Requests to the trajectory optimizer and its replies (docs/trajopt.md): reliable, volatile (a request is for
         the service running now), unkeyed (the request id is a field: docs/trajopt.md); keep-last 256 holds
         the replies of many requests in flight (progress ones included) until the readers take them. -->
    <data_writer profile_name="request">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>5</sec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec></lease_duration><announcement_period><nanosec>250000000</nanosec></announcement_period></liveliness>
      </qos>
      <!-- a sample written before the reader matched our writer is resent on the next heartbeat: keep it short -->
      <times><heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="request">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
    </data_reader>
  </profiles>
</dds>

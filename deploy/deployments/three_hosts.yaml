# A run spread over three hosts (issue 15, docs/deployment.md): the plants on one, the world (atmosphere and ship)
# on another, the crew (autopilot, pilot, trajectory optimizer) with the recorder and the orchestrator on the third.
# The addresses are those of the test network's hosts 1–3 (tests/integration/test-network up NAME 3); on real
# machines, give theirs.
description: plant; world; crew, recorder and orchestrator
hosts:
  - name: plant_host
    address: 10.237.0.1
    services: [plant]
  - name: world_host
    address: 10.237.0.2
    services: [atmosphere, ship]
  - name: crew_host
    address: 10.237.0.3
    services: [autopilot, pilot, trajopt, recorder]
orchestrator: crew_host
discovery:                          # Fast DDS discovery servers (`fastdds discovery`), started by `landsim host`
  primary: {host: world_host, port: 11811}
  backup: {host: crew_host, port: 11812}
transport: udp                      # between hosts; shared memory within one
domain: 0                           # the DDS domain of the deployment's runs, one run at a time
lease: 10 s                         # a participant not heard from for this long is gone: a shorter link cut only pauses the run

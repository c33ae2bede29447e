# The shared world's four vehicles split over two hosts (issue 15, docs/deployment.md "Services split by vehicle"):
# vehicles 1 and 2 are flown (plant) and guided (autopilot) on plant_host, vehicles 3 and 4 on crew_host beside the
# recorder and the orchestrator; the world (atmosphere and ship) on world_host. The addresses are those of the test
# network's hosts 1–3 (tests/integration/test-network up NAME 3); on real machines, give theirs.
description: vehicles 1-2 on one host, 3-4 on another, the world on a third
hosts:
  - name: plant_host
    address: 10.237.0.1
    services: [plant, autopilot]
    vehicles: {plant: [1, 2], autopilot: [1, 2]}
  - name: world_host
    address: 10.237.0.2
    services: [atmosphere, ship]
  - name: crew_host
    address: 10.237.0.3
    services: [plant, autopilot, pilot, trajopt, recorder]
    vehicles: {plant: [3, 4], autopilot: [3, 4]}
orchestrator: crew_host
discovery:
  primary: {host: world_host, port: 11811}
  backup: {host: crew_host, port: 11812}
transport: udp
domain: 0
lease: 10 s

# docs/specification.md §14, [S]: three 747s brought onto the moving ship's final-approach line by the minimum-time bank program
# (libs/guidance, flown by the roll channel: libs/control/ship_line_guidance) in one world with the ship service —
# level at 300 m, 80 m/s, γ0 = 30°; a 10 kt wind. The approach and landing on the deck are not modelled yet.
description: three aircraft onto the moving ship's approach line, one world
aircraft: ../aircraft/b747-100.yaml
configuration: approach_flaps20
frame: 0.01 s
runway_heading: 0 deg
atmosphere:
  wind: {speed: 10 kt, direction: 300 deg, convention: meteorological}
ship:
  x: 0 m
  z: 0 m
  course: 0 deg
  speed: 12 m/s
  drift: 0 deg
  approach_bearing: 0 deg
vehicles:
  - name: parallel, 2 km right
    initial:
      trim: {airspeed: 80 m/s, height: 300 m, x: -7000 m, z: 2000 m, heading: 0 deg}
    ship_approach: &approach {altitude: 300 m, airspeed: 80 m/s, bank_limit: 30 deg}
  - name: converging from the left
    initial:
      trim: {airspeed: 80 m/s, height: 300 m, x: -6000 m, z: -3000 m, heading: -45 deg}
    ship_approach: *approach
  - name: head-on, 3 km left
    initial:
      trim: {airspeed: 80 m/s, height: 300 m, x: -2000 m, z: -3000 m, heading: 180 deg}
    ship_approach: *approach
end: {time: 150 s, touchdown: false}

# An open-loop elevator step (issue 11, "Autopilot swapped"; docs/runtime.md "Replacing a service"): the default
# approach, trimmed, for 15 s on the trim controls plus 1 deg of elevator (trailing edge down) from 5 s on. The
# Cyclone autopilot of tests/interop flies the same controls in landsim-autopilot's place.
# The script interpolates linearly between its points and holds the last one: no frame (t = k × 0.01 s) falls
# strictly between 4.995 s and 5 s, so every frame's increment is exactly 0 (t ≤ 4.99 s) or exactly 1 deg (t ≥ 5 s).
description: trimmed 3-degree approach, open loop, +1 deg elevator step at 5 s
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
runway_heading: 90 deg
atmosphere:
  density: seed_law
  wind: {speed: 5 m/s, direction: 90 deg, convention: meteorological}
initial:
  trim:
    airspeed: 140 kt
    flight_path: -3 deg
    flight_path_reference: ground
    height: 300 m
    x: -5724 m
    track: 0 deg
controls:
  - {t: 4.995 s, dB: 0 deg}
  - {t: 5 s, dB: 1 deg, comment: the step}
end:
  time: 15 s
  touchdown: true

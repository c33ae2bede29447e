# docs/specification.md §13: the anthropocentric autoland (the pilot's own flare, docs/pilot-landing.md) and the modelled pilot taking
# over at 60 m on the glideslope — the pilot service publishes what he would do all along, and flies from there.
description: anthropocentric autoland, the pilot takes over at 60 m
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
atmosphere:
  density: seed_law
initial:
  trim: {airspeed: 140 kt, height: 450 m, x: -15000 m, z: -1500 m, heading: -45 deg}
autoland: {vectoring_heading: -45 deg, altitude: 450 m, airspeed: 140 kt, desired_trajectory: anthropocentric}
pilot:
  glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
  flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.001309}   # K_y = 0.075 deg/m
  flare_height: 32.4 m
  flare_thrust: R2
  airspeed: 140 kt
takeover: {height: 60 m}
end: {time: 300 s, touchdown: true}

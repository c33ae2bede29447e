# docs/specification.md §13: the anthropocentric autoland beside a conventional one, each with the same modelled pilot ready to take
# over (docs/pilot-landing.md). Vectored at 45° onto the localizer 15 km out at 450 m, glideslope capture from below,
# flare, touchdown; calm air. `landsim takeover-study` flies this file with takeovers all along the approach.
description: anthropocentric and conventional autoland, the same pilot ready to take over
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
atmosphere:
  density: seed_law
vehicles:
  - name: anthropocentric
    initial:
      trim: {airspeed: 140 kt, height: 450 m, x: -15000 m, z: -1500 m, heading: -45 deg}
    autoland: {vectoring_heading: -45 deg, altitude: 450 m, airspeed: 140 kt, desired_trajectory: anthropocentric}
    pilot: &pilot
      glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
      flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.001309}   # K_y = 0.075 deg/m
      flare_height: 32.4 m     # H_opt and the law of `landsim flare-zone deploy/scenarios/pilot_landing.yaml`
      flare_thrust: R2
      airspeed: 140 kt
  - name: conventional
    initial:
      trim: {airspeed: 140 kt, height: 450 m, x: -15000 m, z: -1500 m, heading: -45 deg}
    autoland: {vectoring_heading: -45 deg, altitude: 450 m, airspeed: 140 kt, flare_height: 15 m, flare_thrust: R2}
    pilot: *pilot
end: {time: 300 s, touchdown: true}

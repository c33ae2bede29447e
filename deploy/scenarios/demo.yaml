# `make demo` (docs/specification.md §13, docs/architecture.md "What it is"): the anthropocentric autoland — flying the modelled pilot's own flare
# (docs/pilot-landing.md) — beside a conventional autoland (flare at 15 m, throttle held), each flown once to the
# ground by the automatics and once with the pilot taking over at his own flare height, in one shared world: light
# Dryden turbulence, a crosswind, the ship — every service a process, the pilot's would-be controls on the topic.
description: anthropocentric and conventional autoland, with and without a pilot takeover, one world
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
runway_heading: 0 deg
atmosphere:
  wind: {speed: 10 kt, direction: 300 deg, convention: meteorological}
  turbulence: {intensity: light, seed: 44}
ship:
  x: 2000 m
  z: 500 m
  course: 10 deg
  speed: 12 m/s
  drift: 2 deg
  approach_bearing: -9 deg
vehicles:
  - name: anthropocentric
    initial: &start
      trim: {airspeed: 140 kt, height: 450 m, x: -15000 m, z: -1500 m, heading: -45 deg}
    autoland: &anthropocentric {vectoring_heading: -45 deg, altitude: 450 m, airspeed: 140 kt,
                                desired_trajectory: anthropocentric}
    pilot: &pilot
      glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
      flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.001309}   # K_y = 0.075 deg/m
      flare_height: 32.4 m     # H_opt and the law of `landsim flare-zone deploy/scenarios/pilot_landing.yaml`
      flare_thrust: R2
      airspeed: 140 kt
  - name: anthropocentric, takeover
    initial: *start
    autoland: *anthropocentric
    pilot: *pilot
    takeover: {height: 32.4 m}    # the pilot's own flare height
  - name: conventional
    initial: *start
    autoland: &conventional {vectoring_heading: -45 deg, altitude: 450 m, airspeed: 140 kt, flare_height: 15 m,
                             flare_thrust: R2}
    pilot: *pilot
  - name: conventional, takeover
    initial: *start
    autoland: *conventional
    pilot: *pilot
    takeover: {height: 32.4 m}    # the pilot's own flare height
end: {time: 300 s, touchdown: true}

# Four guidance variants in one shared world (the runtime issue's shared-world scenario): one atmosphere with
# moderate Dryden turbulence and a crosswind, one ship, four 747s — the modelled pilot on the glideslope (the pilot
# service, docs/specification.md §9) and three autopilot holds — in the same field.
description: four variants, one world (turbulence, crosswind, ship)
aircraft: ../aircraft/b747-100.yaml
configuration: approach_flaps20
frame: 0.01 s
runway_heading: 0 deg
atmosphere:
  wind: {speed: 10 kt, direction: 300 deg, convention: meteorological}
  turbulence: {intensity: moderate, seed: 44}
ship:
  x: 2000 m
  z: 500 m
  course: 10 deg
  speed: 12 m/s
  drift: 2 deg
  approach_bearing: -9 deg
vehicles:
  - name: pilot, glideslope
    configuration: landing_flaps30
    initial:
      trim: {airspeed: 72 m/s, flight_path: -3 deg, height: 300 m, x: -5724.3 m, z: 0 m, track: 0 deg}
    pilot: {airspeed: 72 m/s}
  - name: altitude + speed hold
    initial:
      trim: {airspeed: 80 m/s, height: 300 m, x: -5600 m, z: 150 m, track: 0 deg}
    autopilot: {altitude: 300 m, airspeed: 80 m/s, heading: 0 deg}
  - name: climb to 400 m
    initial:
      trim: {airspeed: 80 m/s, height: 300 m, x: -5500 m, z: -150 m, track: 0 deg}
    autopilot: {altitude: 400 m, airspeed: 80 m/s, heading: 0 deg}
  - name: turn left 30 deg
    initial:
      trim: {airspeed: 85 m/s, height: 350 m, x: -5800 m, z: 300 m, track: 0 deg}
    autopilot: {altitude: 350 m, airspeed: 85 m/s, heading: 30 deg}
end:
  time: 60 s
  touchdown: true

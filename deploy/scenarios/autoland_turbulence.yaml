# The automatic landing of docs/specification.md §5–§7: a Boeing 747-100 vectored at 45° onto the localizer 15 km out, level at
# 450 m, glideslope capture from below, flare, touchdown — the loops designed from the aircraft's own
# linearization (docs/autopilot-design.md), in moderate Dryden turbulence with a headwind.
description: automatic landing from vectoring at 45 degrees, moderate turbulence and a 5 m/s headwind
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
runway_heading: 90 deg
atmosphere:
  density: seed_law
  wind: {speed: 5 m/s, direction: 90 deg, convention: meteorological}
  turbulence: {intensity: moderate, seed: 11, modes: 256}
initial:
  trim: {airspeed: 140 kt, height: 450 m, x: -15000 m, z: -1500 m, heading: -45 deg}
autoland: {vectoring_heading: -45 deg, altitude: 450 m, airspeed: 140 kt, flare_height: 15 m}
end: {time: 400 s, touchdown: true}

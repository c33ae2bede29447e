# The base of the four-variant campaign (deploy/campaigns/four_variants.yaml, docs/campaigns.md): four 747-100s in
# one shared world of light Dryden turbulence and a headwind — the automatic landing of docs/specification.md §5–§7 with the flare
# thrust laws R2 and R1 (docs/specification.md §10), the modelled pilot from the glideslope (docs/specification.md §9) and the autoland that the pilot
# takes over at 60 m (docs/specification.md §13). The autolands join the localizer from 25° and capture the glideslope from below
# 5.5 km out; about 85 s of flight each, so that a 40-run campaign is a short test.
description: four variants for a touchdown-dispersion campaign (autoland R2, autoland R1, pilot, takeover)
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
runway_heading: 90 deg
atmosphere:
  density: seed_law
  wind: {speed: 5 m/s, direction: 90 deg, convention: meteorological}
  turbulence: {intensity: light, seed: 11, modes: 64}
ils: {glideslope_angle: 3 deg, glideslope_offset: 0 deg, localizer_offset: 0 deg}   # dispersed by the campaign
loading: {mass: 564032 lb, cg: 25}                                                   # the aircraft file's, dispersed
vehicles:
  - name: autoland R2
    initial:
      trim: {airspeed: 140 kt, height: 150 m, x: -5500 m, z: -300 m, heading: -25 deg}
    autoland: {vectoring_heading: -25 deg, altitude: 150 m, airspeed: 140 kt, flare_height: 15 m}
  - name: autoland R1
    initial:
      trim: {airspeed: 140 kt, height: 150 m, x: -5500 m, z: -300 m, heading: -25 deg}
    autoland: {vectoring_heading: -25 deg, altitude: 150 m, airspeed: 140 kt, flare_height: 15 m, flare_thrust: R1}
  - name: pilot
    initial:
      trim: {airspeed: 140 kt, flight_path: -3 deg, flight_path_reference: ground, height: 150 m, x: -2862 m, z: 0 m, track: 0 deg}
    pilot:
      glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
      flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.001309}   # K_y = 0.075 deg/m
      flare_height: 32.4 m
      flare_thrust: R2
      airspeed: 140 kt
  - name: takeover
    initial:
      trim: {airspeed: 140 kt, height: 150 m, x: -5500 m, z: -300 m, heading: -25 deg}
    autoland: {vectoring_heading: -25 deg, altitude: 150 m, airspeed: 140 kt, flare_height: 15 m}
    pilot:
      glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
      flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.001309}   # K_y = 0.075 deg/m
      flare_height: 32.4 m
      flare_thrust: R2
      airspeed: 140 kt
    takeover: {height: 60 m}
end: {time: 120 s, touchdown: true}

# SPEC §10 on the deck of ship_landing.yaml (docs/ship-landing.md): the deck's axes move at constant velocity, so a
# landing on it is a landing on a runway at rest in the wind over the deck — here 31.9 kt straight down the angled
# deck (the ship's 12 m/s and the 10 kt wind of ship_landing.yaml). The pilot of pilot_landing.yaml, his flare
# height and law from `landsim flare-zone` on this file: the flare he would fly onto that deck.
description: the modelled pilot lands from the glideslope in the wind over the ship's deck
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
atmosphere:
  density: seed_law
  wind: {speed: 31.9 kt, direction: 0 deg, convention: meteorological}
initial:
  trim: {airspeed: 140 kt, height: 80 m, x: -1526.5 m, flight_path: -3 deg}
pilot: &pilot
  glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
  flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.002827}   # K_y = 0.162 deg/m, in rad/m
  flare_height: 36.2 m      # H_opt of `landsim flare-zone` on this file
  flare_thrust: R1
  airspeed: 140 kt
end: {time: 120 s, touchdown: true}

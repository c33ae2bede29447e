# docs/specification.md §9, §10: the modelled pilot lands the Boeing 747-100 from the glideslope (80 m), calm air — the seed's pilot
# (T_D = 2 s, T1 = 0.2 s; our reaction delay 0.3 s) with its glideslope gain K_stab, the flare gain K_y and the
# flare height and thrust law of the flare-zone optimum (`landsim flare-zone` on this file; docs/pilot-landing.md).
description: the modelled pilot lands from the glideslope, calm air
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
atmosphere:
  density: seed_law
initial:
  trim: {airspeed: 140 kt, height: 80 m, x: -1526.5 m, flight_path: -3 deg}
pilot:
  glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
  flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.001309}   # K_y = 0.075 deg/m, in rad/m
  flare_height: 32.4 m      # H_opt of `landsim flare-zone` on this file
  flare_thrust: R2
  airspeed: 140 kt
end: {time: 120 s, touchdown: true}

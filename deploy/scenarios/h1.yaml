# The seed's point H1 ([A] Table 1, docs/specification.md §11): the start of the glideslope capture, 12 km out at 862 m,
# integrated open loop. The seed's throttle, rudder and ailerons; the elevator is our 747's own trim elevator at
# H1's airspeed and height (`landsim trim deploy/aircraft/b747-100.yaml --airspeed 107.7 --height 862`),
# because the seed's δB = −0.08905 rad trims the seed's (unpublished) aircraft: on ours it is a strong nose-up
# input that takes α past the data's 15° after 16 s (docs/validation-airframe.md).
description: seed point H1, open loop
aircraft: ../aircraft/b747-100.yaml
configuration: approach_flaps20
frame: 0.01 s
initial:
  state:
    Vx1: 107 m/s
    Vy1: -12.38 m/s
    Vz1: -1.923 m/s
    wx1: -1.342e-2 rad/s
    wy1: -1.992e-2 rad/s
    wz1: -1.812e-3 rad/s
    psi: 4.847e-2 rad
    theta: -5.855e-2 rad
    gamma: 2.035e-2 rad
    Xg: -1.208e4 m
    Yg: 862.2 m
    Zg: 551.8 m
  controls: {dT: 0.1469, dB: 0.06237 rad, dH: 0 rad, dA: 0 rad}
end:
  time: 60 s

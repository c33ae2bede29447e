# docs/specification.md §14 then §5–§7, §13 (docs/ship-landing.md): three 747s landed on the moving ship's deck in one world. Each is
# brought onto the ship's final-approach line by the minimum-time bank program (joining it at least 9 km behind the
# touchdown point, [S]'s x_m ≤ x_r, so that the glideslope is met from below), then the autoland flies the
# localizer, glideslope and flare in the deck's axes. Variants: the conventional autoland, the anthropocentric one
# (the pilot's own flare), and the anthropocentric one with the pilot taking over at his flare height.
description: three variants landed on the moving ship's deck, one world
aircraft: ../aircraft/b747-100.yaml
configuration: landing_flaps30
frame: 0.01 s
runway_heading: 0 deg
atmosphere:
  wind: {speed: 10 kt, direction: 334.5 deg, convention: meteorological}   # down the angled deck (see below)
ship:
  x: 0 m
  z: 0 m
  course: 0 deg
  speed: 12 m/s
  drift: 2 deg
  approach_bearing: 9 deg       # an angled deck: the line 9° to port of the centreline, as carriers have it
vehicles:
  - name: conventional
    initial:
      trim: {airspeed: 140 kt, height: 300 m, x: -16000 m, z: 2500 m, heading: 0 deg}
    ship_approach: &approach {altitude: 300 m, airspeed: 140 kt, bank_limit: 30 deg, along_limit: -9000 m}
    autoland: {vectoring_heading: 0 deg, altitude: 300 m, airspeed: 140 kt, flare_height: 15 m, flare_thrust: R2}
  - name: anthropocentric
    initial:
      trim: {airspeed: 140 kt, height: 300 m, x: -15000 m, z: -3000 m, heading: -45 deg}
    ship_approach: *approach
    autoland: &anthropocentric {vectoring_heading: 0 deg, altitude: 300 m, airspeed: 140 kt,
                                desired_trajectory: anthropocentric}
    pilot: &pilot               # the pilot of pilot_landing.yaml, his flare for this deck:
      glideslope: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.0015}
      flare: {T_D: 2 s, T1: 0.2 s, delay: 0.3 s, gain: 0.001309}   # K_y = 0.075 deg/m
      flare_height: 26.2 m     # H_opt of `landsim flare-zone deploy/scenarios/ship_landing.yaml --vehicle 2`
      flare_thrust: R4           # ties R2 there; idling once the path turns up, it stops a float in more wind (docs/ship-landing.md)
      airspeed: 140 kt
  - name: anthropocentric, takeover
    initial:
      trim: {airspeed: 140 kt, height: 300 m, x: -10000 m, z: 3000 m, heading: 30 deg}   # X_r binds: it goes round
    ship_approach: *approach
    autoland: *anthropocentric
    pilot: *pilot
    takeover: {height: 26.2 m}    # the pilot's own flare height on this deck
# The deck: the 747 is the aircraft we model, so a notional deck of its size — the ramp 300 m before the touchdown
# point, a landing area 60 m wide (half of it less half the main-gear track) whose touchdown zone runs 100…700 m past
# the ramp. Stopping on it is not modelled (docs/ship-landing.md).
tolerances: {threshold_x: -300 m, min_past_threshold: 100 m, max_past_threshold: 700 m, max_lateral: 24 m}
end: {time: 400 s, touchdown: true}

# Forty landings of four guidance variants, each run flying all four in the same dispersed world (docs/campaigns.md):
# what a touchdown-dispersion analysis after FAA AC 120-28D varies — the wind and turbulence, the weight and CG, the
# ILS beams, the start, the pilot. The test campaign of `make test` (tests/integration/test_campaign_runs.cpp,
# test_campaign_slurm.cpp).
description: touchdown dispersion of four variants, forty runs
scenario: ../scenarios/campaign_base.yaml
runs: 40
seed: 20261216
variants: [autoland R2, autoland R1, pilot, takeover]
dispersions:
  - key: atmosphere.wind.speed              # the mean wind at the reference height
    truncated_normal: {mean: 5 m/s, sigma: 3 m/s, low: 0 m/s, high: 12 m/s}
  - key: atmosphere.wind.direction          # from within 60° of the runway's heading (a headwind to a crosswind)
    uniform: {low: 30 deg, high: 150 deg}
  - key: atmosphere.turbulence.intensity
    choice: {values: [light, moderate], weights: [3, 1]}
  - key: atmosphere.turbulence.seed
    uniform_integer: {low: 1, high: 1000000}
  - key: loading.mass                       # landing weights from 80 % of the maximum to the maximum
    uniform: {low: 451000 lb, high: 564032 lb}
  - key: loading.cg                         # % MAC about the data's 25 (docs/aircraft-b747.md "Loading limits")
    truncated_normal: {mean: 25, sigma: 3, low: 18, high: 32}
  - key: ils.glideslope_angle               # published glide path angles of ILS procedures
    choice: {values: [2.75 deg, 3 deg, 3.25 deg], weights: [1, 4, 1]}
  - key: ils.glideslope_offset              # the glide path's misalignment, ±7.5 % of 3° at 3 σ (ICAO Annex 10)
    normal: {mean: 0 deg, sigma: 0.07 deg}
  - key: ils.localizer_offset               # the course's misalignment, ±10.5 m at the threshold at 3 σ
    normal: {mean: 0 deg, sigma: 0.05 deg}
  - key: vehicles[*].initial.trim.z         # the start off the localizer's line, each vehicle's own
    normal: {mean: 0 m, sigma: 20 m}
    offset: true
  - key: vehicles[*].initial.trim.airspeed  # the start's speed error
    normal: {mean: 0 kt, sigma: 2 kt}
    offset: true
  - key: vehicles[*].pilot.glideslope.delay # the pilot's reaction delay (docs/specification.md §9), pilot and takeover variants
    truncated_normal: {mean: 0.3 s, sigma: 0.05 s, low: 0.2 s, high: 0.45 s}
  - key: vehicles[takeover].takeover.height # where the pilot takes over (docs/specification.md §13)
    uniform: {low: 30 m, high: 100 m}

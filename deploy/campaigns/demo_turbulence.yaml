# make demo's world (deploy/scenarios/demo.yaml: light Dryden turbulence, 10 kt from 300°, the ship) flown over
# forty draws of its turbulence field — how often each of its four landings, the two takeovers at the pilot's flare
# height among them, is within the tolerances (docs/pilot-landing.md, "make demo"). The seed is the only dispersion.
description: make demo's four landings over forty turbulence seeds
scenario: ../scenarios/demo.yaml
runs: 40
seed: 20261224
dispersions:
  - key: atmosphere.turbulence.seed
    uniform_integer: {low: 1, high: 1000000}

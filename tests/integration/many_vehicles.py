#!/usr/bin/env python3
"""A world of N vehicles (issue 37, docs/performance.md "Many vehicles"): shared_world.yaml's four variants copied until
there are N, each copy 200 m further out and 200 m · tan 3° higher (its altitude hold's target with it), so that every
copy flies the same approach as the first, in the same turbulent field, beside the others.

Usage: many_vehicles.py SOURCE_DIR N SECONDS OUT.yaml — the aircraft found from SOURCE_DIR, the flight ended at SECONDS.
Used by tests/integration/test_many_vehicles.cpp and tests/bench/many_vehicles.sh.
"""
import math
import re
import sys

import yaml

STEP = 200.0  # m further out a copy
RISE = STEP * math.tan(math.radians(3.0))  # m higher: on the glideslope of the first copy


def metres(text):
    value, unit = str(text).split()
    if unit != "m":
        raise ValueError(f"expected metres, got {text!r}")
    return float(value)


def copy_of(vehicle, copy):
    v = yaml.safe_load(yaml.safe_dump(vehicle))  # deep copy
    v["name"] = f"{copy + 1}/{v['name']}"
    trim = v["initial"]["trim"]
    trim["x"] = f"{metres(trim['x']) - STEP * copy:.1f} m"
    trim["height"] = f"{metres(trim['height']) + RISE * copy:.3f} m"
    if "autopilot" in v and "altitude" in v["autopilot"]:
        v["autopilot"]["altitude"] = f"{metres(v['autopilot']['altitude']) + RISE * copy:.3f} m"
    return v


def main():
    source, count, seconds, out = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
    with open(f"{source}/deploy/scenarios/shared_world.yaml") as f:
        scenario = yaml.safe_load(f)
    scenario["aircraft"] = re.sub(r"^\.\./aircraft/", f"{source}/deploy/aircraft/", scenario["aircraft"])
    base = scenario["vehicles"]
    scenario["vehicles"] = [copy_of(base[i % len(base)], i // len(base)) for i in range(count)]
    scenario["description"] = f"{count} vehicles: shared_world.yaml's four variants, copied (issue 37)"
    scenario["end"]["time"] = f"{seconds:g} s"
    with open(out, "w") as f:
        yaml.safe_dump(scenario, f, sort_keys=False)


if __name__ == "__main__":
    main()

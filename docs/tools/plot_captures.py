#!/usr/bin/env python3
"""Top view of the localizer captures of docs/specification.md §7 at every intercept angle (docs/autopilot-design.md): the tracks
that `LocalizerCapture.*` (tests/unit/control/test_localizer_capture.cpp) writes when LANDSIM_CAPTURES_CSV is set.
`make docs-plots` runs it."""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {0.0: ("-", "calm"), 10.0: ("--", "10 m/s crosswind to +Z"), -10.0: (":", "10 m/s crosswind to −Z")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tracks", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    flights = defaultdict(list)
    done = set()  # the tests fly some flights twice: keep each one's first run (its time restarts at 0)
    with open(a.tracks) as f:
        for r in csv.DictReader(f):
            key = (float(r["distance"]), float(r["intercept_deg"]), float(r["crosswind"]), r["start"], r["lead"])
            if float(r["t"]) == 0 and flights[key]:
                done.add(key)
            if key not in done:
                flights[key].append((float(r["x"]) / 1000, float(r["z"]), float(r["ddm"])))
    fig, ax = plt.subplots(3, 1, figsize=(13, 13))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    angles = sorted({k[1] for k in flights})
    for panel, distance in zip(ax[:2], (15000.0, 10000.0)):
        for (d, angle, wind, start, lead), pts in sorted(flights.items()):
            if d != distance or start != "z_turn" or lead != "1":
                continue
            style, label = STYLE[wind]
            panel.plot([p[0] for p in pts], [p[1] for p in pts], style, color=colors[angles.index(angle)],
                       label=f"{angle:.0f}°" if wind == 0.0 else None, lw=1.2)
        panel.axhline(0, color="k", lw=0.6)
        panel.set_xlabel("Xg, km (aim point at 0)")
        panel.set_ylabel("Zg, m")
        panel.set_title(f"capture from {distance / 1000:.0f} km: turn from Zзад (solid calm, dashed/dotted ±10 m/s crosswind)")
        panel.legend(title="Δφвект", loc="lower right", ncol=5)
        panel.grid(alpha=0.3)
        panel.set_ylim(-2500, 600)
        panel.set_xlim(-distance / 1000 - 1.8, -distance / 1000 + 6)
    ddm = ax[2]
    for (d, angle, wind, start, lead), pts in sorted(flights.items()):
        if d != 15000.0 or wind != 0.0 or angle not in (60.0, 90.0) or lead != "1":
            continue
        style = "-" if start == "z_turn" else "--"
        ddm.plot([p[0] for p in pts], [p[2] for p in pts], style, color=colors[angles.index(angle)],
                 label=f"{angle:.0f}°, {'turn from Zзад' if start == 'z_turn' else 'turn on εk linear zone'}")
    ddm.axhline(0.1, color="r", lw=0.6, ls=":")
    ddm.axhline(-0.1, color="r", lw=0.6, ls=":")
    ddm.set_xlim(-16, -9)
    ddm.set_xlabel("Xg, km")
    ddm.set_ylabel("localizer DDM")
    ddm.set_title("Zзад start against the εk-only start of [Z] (15 km, calm); ±0.1 DDM dotted")
    ddm.legend()
    ddm.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()

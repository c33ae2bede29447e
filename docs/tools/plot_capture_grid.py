#!/usr/bin/env python3
"""Top view of the full autoland's localizer captures over issue 17's grid (docs/autopilot-design.md, "The capture
grid of the full autoland"): the tracks `Autoland.TheLocalizerCaptureGrid` (tests/unit/sim/test_autoland.cpp) writes
when LANDSIM_CAPTURE_GRID_CSV is set, one panel a distance and air, the overshoot beyond the course in the legend.
`make docs-plots` runs it."""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AIRS = ["calm", "moderate turbulence", "10 m/s across", "-10 m/s across"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tracks", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    tracks = defaultdict(list)
    with open(a.tracks) as f:
        for r in csv.DictReader(f):
            tracks[(float(r["distance"]), r["air"], float(r["intercept_deg"]))].append(
                (float(r["x"]) / 1000, float(r["z"]), float(r["localizer_ddm"])))
    distances = sorted({k[0] for k in tracks}, reverse=True)
    angles = sorted({k[2] for k in tracks})
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(len(distances), len(AIRS), figsize=(20, 8), sharey=True, squeeze=False)
    for i, d in enumerate(distances):
        for j, air in enumerate(AIRS):
            ax = axes[i][j]
            for angle in angles:
                pts = tracks.get((d, air, angle), [])
                if not pts:
                    continue
                over, crossed = 0.0, False
                for _, z, ddm in pts:
                    crossed = crossed or z > 0
                    over = max(over, ddm) if crossed else over
                ax.plot([p[0] for p in pts], [p[1] for p in pts], color=colors[angles.index(angle)], lw=1.1,
                        label=f"{angle:.0f}°: {over:.3f} DDM" + (" > 0.1" if over > 0.1 else ""))
            ax.axhline(0, color="k", lw=0.6)
            ax.set_title(f"{d / 1000:.0f} km, {air}")
            ax.set_xlabel("Xg, km (aim point at 0)")
            ax.set_xlim(-d / 1000 - 0.5, -d / 1000 + 6)
            ax.set_ylim(-2500, 300)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, loc="lower right", title="Δφвект: overshoot")
        axes[i][0].set_ylabel("Zg, m")
    fig.suptitle("full autoland (flaps 30, 140 kt): localizer captures, docs/specification.md §7 asks ≤ 0.1 DDM beyond the course")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()

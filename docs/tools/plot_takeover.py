#!/usr/bin/env python3
"""The takeover study of docs/specification.md §13 (docs/pilot-landing.md): the largest elevator and height difference from each
autoland variant's own landing after the pilot takes over, at every takeover point — the CSV that
`landsim takeover-study SCENARIO --csv FILE` writes. `make docs-plots` runs it."""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--study", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.study)))
    points = list(dict.fromkeys(r["point"] for r in rows))
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    fig, ax = plt.subplots(1, 2, figsize=(15, 5))
    width = 0.8 / len(variants)
    for i, v in enumerate(variants):
        mine = {r["point"]: r for r in rows if r["variant"] == v}
        xs = [k + i * width for k in range(len(points))]
        for panel, key in ((ax[0], "max_elevator_difference_deg"), (ax[1], "max_height_difference_m")):
            bars = panel.bar(xs, [float(mine[p][key]) for p in points], width, label=v)
            for b, p in zip(bars, points):
                if mine[p]["within"] != "1":
                    b.set_hatch("//")
    for panel, title in ((ax[0], "largest elevator difference after the takeover, deg"),
                         (ax[1], "largest height difference after the takeover, m")):
        panel.set_xticks([k + 0.4 - width / 2 for k in range(len(points))])
        panel.set_xticklabels(points, rotation=30, ha="right")
        panel.set_yscale("log")
        panel.set_title(title)
        panel.grid(alpha=0.3, axis="y", which="both")
        colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        panel.legend(handles=[Patch(color=colors[i], label=v) for i, v in enumerate(variants)], loc="upper center",
                     title="autoland (hatched: touchdown outside the tolerances)")
    fig.suptitle("The pilot takes over from the autoland (10 s window, calm air, deploy/scenarios/takeover_study.yaml)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()

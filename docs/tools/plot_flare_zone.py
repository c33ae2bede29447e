#!/usr/bin/env python3
"""The allowable flare-height zones of docs/specification.md §10 for the four thrust laws (the seed's Fig. 5): the CSV that
`landsim flare-zone SCENARIO --chart-csv FILE` writes (docs/pilot-landing.md). `make docs-plots` runs it."""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {"R1": "R1: throttle ∝ height", "R2": "R2: throttle held", "R3": "R3: idle",
         "R4": "R4: idle once the path turns up"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--zones", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.zones)))
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.5), sharey=True)
    best = None
    for r in rows:
        lo, hi = float(r["h_min"]), float(r["h_max"])
        if not math.isnan(lo) and (best is None or (hi - lo) / (0.5 * (lo + hi)) > best[0]):
            best = ((hi - lo) / (0.5 * (lo + hi)), r["law"], float(r["k_y_deg_per_m"]), lo, hi)
    for ax, law in zip(axes, ("R1", "R2", "R3", "R4")):
        pts = [(float(r["k_y_deg_per_m"]), float(r["h_min"]), float(r["h_max"])) for r in rows if r["law"] == law]
        k = [p[0] for p in pts]
        ax.fill_between(k, [p[1] for p in pts], [p[2] for p in pts], color="tab:green", alpha=0.45, step=None,
                        label="allowable flare heights")
        ax.plot(k, [p[1] for p in pts], "v-", color="tab:red", ms=4, label="H_min (below: sink too high)")
        ax.plot(k, [p[2] for p in pts], "^-", color="tab:blue", ms=4, label="H_max (above: too long, or too slow)")
        if best and best[1] == law:
            ax.plot([best[2]], [0.5 * (best[3] + best[4])], "k*", ms=12, label="optimum H_opt")
        ax.set_xscale("log")
        ax.set_xlim(0.07, 3.2)
        ax.set_title(NAMES[law])
        ax.set_xlabel("K_y, deg of elevator per m")
        ax.grid(alpha=0.3, which="both")
        if not pts or all(math.isnan(p[1]) for p in pts):
            ax.text(0.5, 0.5, "no allowable height", transform=ax.transAxes, ha="center")
    axes[0].set_ylabel("flare-start height (main gear), m")
    axes[0].legend(loc="upper right", fontsize=8)
    fig.suptitle("Allowable flare-height zones of the modelled pilot (T_D 2 s, T1 0.2 s, τ 0.3 s), B747-100, calm air; touchdown within 61–823 m, sink ≤ 1.83 m/s, speed ≥ approach − 10 kt")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""A synthetic glideslope record and its identified compensatory-pilot fit (docs/pilot.md, docs/specification.md §9):
    ./build-p/tests/unit/pilot_identification_report /tmp/pilot_record.csv
    python3 docs/tools/plot_pilot_fit.py /tmp/pilot_record.csv docs/img/pilot_identification.png"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi


def main():
    src, out = sys.argv[1], sys.argv[2]
    with open(src) as f:
        title = f.readline().lstrip("# ").strip()
        rows = list(csv.DictReader(f))
    t = [float(r["t"]) for r in rows]
    dh = [float(r["dh"]) for r in rows]
    dd = [float(r["ddelta"]) * DEG for r in rows]
    fit = [float(r["fit"]) * DEG for r in rows]
    fig, ax = plt.subplots(3, 1, figsize=(11, 9), gridspec_kw={"height_ratios": [1, 1.3, 1.3]})
    ax[0].plot(t, dh, lw=0.6, color="tab:blue")
    ax[0].set_ylabel("Δh = h − h_gs, m (recorded)")
    ax[0].set_title(title, fontsize=9)
    for a, (t0, t1) in zip(ax[1:], [(t[0], t[-1]), (30.0, 40.0)]):
        idx = [i for i, v in enumerate(t) if t0 <= v <= t1]
        a.plot([t[i] for i in idx], [dd[i] for i in idx], lw=0.6, color="0.55", label="Δδ recorded (with noise)")
        a.plot([t[i] for i in idx], [fit[i] for i in idx], lw=1.2, color="tab:red", label="identified model")
        a.set_ylabel("Δδ elevator, deg")
        a.legend(loc="upper right", fontsize=8)
    ax[2].set_xlabel("t, s (zoom 30…40 s)")
    ax[1].set_xlabel("t, s")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()

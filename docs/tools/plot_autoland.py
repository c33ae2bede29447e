#!/usr/bin/env python3
"""The automatic landing (docs/autopilot-design.md): side view against the glideslope, top view of the localizer
capture, and the controls, for in-process runs of deploy/scenarios/autoland*.yaml. `make docs-plots` runs them."""
import argparse
import math
import os
import sys

import matplotlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "libs", "python"))
import landsim  # noqa: E402  (libs/python/landsim, docs/python.md)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi


def read(folder):
    frames = landsim.load_run(folder).vehicle(1).frames
    return {k: frames[k].to_numpy() for k in frames.columns}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", nargs="+", required=True, help="label=folder")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    runs = [(s.split("=", 1)[0], read(s.split("=", 1)[1])) for s in a.runs]
    fig, ax = plt.subplots(2, 2, figsize=(14, 9))
    side, top, pitch, surfaces = ax[0][0], ax[0][1], ax[1][0], ax[1][1]
    x_gs = [-15000, 0]
    side.plot(x_gs, [-x * math.tan(3 / DEG) for x in x_gs], "k--", lw=0.8, label="glideslope 3°")
    for label, r in runs:
        side.plot(r["Xg"], r["Yg"], label=label)
        top.plot(r["Xg"], r["Zg"], label=label)
        pitch.plot(r["t"], [v * DEG for v in r["theta"]], label=f"{label}: pitch ϑ")
        pitch.plot(r["t"], [v * DEG for v in r["gamma"]], ls=":", label=f"{label}: bank γ")
        surfaces.plot(r["t"], [v * DEG for v in r["dB"]], label=f"{label}: elevator δB")
        surfaces.plot(r["t"], [v * DEG for v in r["dA"]], ls=":", label=f"{label}: aileron δэ")
        surfaces.plot(r["t"], [10 * v for v in r["dT"]], ls="--", label=f"{label}: throttle × 10")
    side.set(xlabel="Xg, m (aim point at 0)", ylabel="height Yg, m", title="side view", ylim=(0, 500))
    top.axhline(0, color="k", lw=0.8, ls="--")
    top.set(xlabel="Xg, m", ylabel="Zg, m (right of the centreline)", title="top view: vectoring 45°, localizer capture")
    pitch.set(xlabel="t, s", ylabel="deg", title="attitude")
    surfaces.set(xlabel="t, s", ylabel="deg (throttle × 10)", title="controls")
    for axis in (side, top, pitch, surfaces):
        axis.grid(True, lw=0.3)
        axis.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)


if __name__ == "__main__":
    main()

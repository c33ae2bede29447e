#!/usr/bin/env python3
"""The glideslope capture of the anthropocentric autoland (docs/specification.md §13, docs/pilot-landing.md): the modelled pilot's
§11 optimal capture path and the height flown along it, beside the conventional capture from the beam — height over
the glideslope, ny and elevator versus Xg. Data: the CSV `AnthropocentricCapture.*`
(tests/unit/sim/test_anthropocentric_capture.cpp) writes when LANDSIM_GLIDESLOPE_CAPTURE_CSV is set.
`make docs-plots` runs it."""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"pilot_path": ("k", "--", "the pilot's §11 capture path"),
         "anthropocentric": ("C0", "-", "anthropocentric autoland (flies the path)"),
         "conventional": ("C3", "-", "conventional autoland (capture from the beam)")}


def by_variant(path):
    """The CSV's rows, grouped by their variant column."""
    rows = defaultdict(list)
    with open(path) as f:
        for r in csv.DictReader(f):
            rows[r["variant"]].append(r)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--captures", required=True, help="the CSV of LANDSIM_GLIDESLOPE_CAPTURE_CSV")
    ap.add_argument("--out", required=True, help="the PNG to write")
    a = ap.parse_args()
    rows = by_variant(a.captures)
    path = rows["pilot_path"]
    x0, x1 = float(path[0]["x"]), float(path[-1]["x"])
    fig, ax = plt.subplots(3, 1, figsize=(11, 11), sharex=True)
    for variant, (color, style, label) in STYLE.items():
        pts = rows[variant]
        x = [float(r["x"]) / 1000 for r in pts]
        ax[0].plot(x, [float(r["h"]) for r in pts], style, color=color, label=label, lw=1.3)
        ax[1].plot(x, [float(r["h"]) - float(r["h_glideslope"]) for r in pts], style, color=color, label=label, lw=1.3)
        if variant != "pilot_path":
            ax[2].plot(x, [float(r["ny"]) for r in pts], style, color=color, label=label, lw=1.3)
    gs = rows["anthropocentric"]
    ax[0].plot([float(r["x"]) / 1000 for r in gs], [float(r["h_glideslope"]) for r in gs], ":", color="0.4",
               label="glideslope 3°")
    ax[1].axhline(0, color="0.4", ls=":", lw=0.8)
    for panel in ax:
        panel.axvspan(x0 / 1000, x1 / 1000, color="C0", alpha=0.07)
        panel.grid(alpha=0.3)
    ax[0].set_ylabel("height Yg, m")
    ax[0].set_ylim(330, 470)
    ax[0].set_title("glideslope capture from level flight at 450 m, 140 kt, calm air (shaded: the pilot's capture, tf = 30 s)")
    ax[0].legend(loc="lower left")
    ax[1].set_ylabel("height above the glideslope, m")
    ax[1].set_ylim(-40, 15)
    ax[2].set_ylabel("ny")
    ax[2].set_xlabel("Xg, km (aim point at 0)")
    ax[2].set_xlim(x0 / 1000 - 1.5, x1 / 1000 + 2.0)
    ax[2].legend(loc="lower left")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The seed's Fig. 7 ([S], docs/specification.md §14) flown on the nonlinear B747 (docs/guidance.md, "Flown on the nonlinear
aircraft"): the tracks `ShipLineGuidance.*` (tests/unit/control/test_ship_line_guidance.cpp) writes when
LANDSIM_SHIP_GUIDANCE_CSV is set. Panels: example 5 on the ground (east, north) with the ship, as Fig. 7; every case
on the line's axes (relative to the moving ship); the bank against time, flown and as the analytic program (γ0 = 30°, from the initial state) has it.
`make docs-plots` runs it."""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tracks", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--ground-case", default="S5", help="the case drawn on the ground (Fig. 7: example 5)")
    a = ap.parse_args()
    rows = defaultdict(list)  # (case, source) -> rows
    with open(a.tracks) as f:
        for r in csv.DictReader(f):
            rows[(r["case"], r["source"])].append({k: (v if k in ("case", "source") else float(v)) for k, v in r.items()})
    cases = sorted({c for c, _ in rows}, key=lambda c: (c[0] != "S", c))
    colors = dict(zip(cases, plt.rcParams["axes.prop_cycle"].by_key()["color"] * 2))

    fig = plt.figure(figsize=(14, 12))
    ground = fig.add_subplot(2, 2, 1)
    line = fig.add_subplot(2, 2, 2)
    bank = fig.add_subplot(2, 1, 2)

    g = a.ground_case
    flown, program = rows[(g, "flown")], rows[(g, "program")]
    ground.plot([r["z"] for r in flown], [r["x"] for r in flown], "-", color="C0", label="aircraft, flown")
    ground.plot([r["z"] for r in program], [r["x"] for r in program], "--", color="C1", label="aircraft, analytic program (γ0 = 30°)")
    ground.plot([r["ship_z"] for r in flown], [r["ship_x"] for r in flown], "-", color="k", lw=2, label="ship")
    ground.plot(flown[0]["ship_z"], flown[0]["ship_x"], "ko")
    ground.set_xlabel("east Zg, m")
    ground.set_ylabel("north Xg, m")
    ground.set_title(f"{g} on the ground (the seed's Fig. 7)")
    ground.set_aspect("equal", adjustable="datalim")
    ground.grid(True)
    ground.legend()

    for c in cases:
        f, p = rows[(c, "flown")], rows[(c, "program")]
        line.plot([r["lateral"] for r in f], [r["along"] for r in f], "-", color=colors[c], label=c)
        line.plot([r["lateral"] for r in p], [r["along"] for r in p], "--", color=colors[c], lw=0.8)
        line.plot(f[0]["lateral"], f[0]["along"], "o", color=colors[c])
    line.axvline(0, color="k", lw=1)
    line.set_xlabel("Z, m (right of the line)")
    line.set_ylabel("X, m (along the line, touchdown point at 0)")
    line.set_title("relative to the moving line: flown (solid), analytic program (dashed)")
    line.set_aspect("equal", adjustable="datalim")
    line.grid(True)
    line.legend(fontsize=8)

    for c in cases:
        f, p = rows[(c, "flown")], rows[(c, "program")]
        bank.plot([r["t"] for r in f], [r["bank_deg"] for r in f], "-", color=colors[c], label=c)
        bank.plot([r["t"] for r in p], [r["bank_deg"] for r in p], "--", color=colors[c], lw=0.8)
    bank.set_xlabel("t, s")
    bank.set_ylabel("bank γ, deg")
    bank.set_title("bank: flown (solid), the analytic ±γ0 / 0 program (dashed)")
    bank.grid(True)
    bank.legend(fontsize=8, ncol=4)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()

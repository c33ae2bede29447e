#!/usr/bin/env python3
"""The landing on the moving deck (docs/ship-landing.md): deploy/scenarios/ship_landing.yaml as
`DeckLanding.*` (tests/unit/sim/test_deck_landing.cpp) writes it when LANDSIM_DECK_LANDING_CSV is set. Panels: the
tracks on the ground with the ship's; the same relative to the moving deck (the line joined behind the ship, X ≤ X_r);
the main-gear height against the distance to the touchdown point with the deck's 3° glideslope; the last 40 s of height
and sink rate. `make docs-plots` runs it."""
import argparse
import csv
import math
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tracks", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--along-limit", type=float, default=-9000.0, help="X_r of the scenario, m")
    a = ap.parse_args()
    rows = defaultdict(list)
    with open(a.tracks) as f:
        for r in csv.DictReader(f):
            rows[r["vehicle"]].append({k: (v if k == "vehicle" else float(v)) for k, v in r.items()})
    names = list(rows)

    fig = plt.figure(figsize=(14, 12))
    ground, deck = fig.add_subplot(2, 2, 1), fig.add_subplot(2, 2, 2)
    profile, flare = fig.add_subplot(2, 2, 3), fig.add_subplot(2, 2, 4)
    longest = max(rows.values(), key=len)
    ground.plot([r["ship_z"] for r in longest], [r["ship_x"] for r in longest], "k-", lw=3, label="ship (touchdown point)")
    for i, n in enumerate(names):
        rs, c = rows[n], f"C{i}"
        ground.plot([r["z"] for r in rs], [r["x"] for r in rs], "-", color=c, label=n)
        ground.plot(rs[0]["z"], rs[0]["x"], "o", color=c)
        ground.plot(rs[-1]["ship_z"], rs[-1]["ship_x"], "x", color=c, ms=10)
        deck.plot([r["deck_z"] for r in rs], [r["deck_x"] for r in rs], "-", color=c, label=n)
        deck.plot(rs[0]["deck_z"], rs[0]["deck_x"], "o", color=c)
        near = [r for r in rs if r["deck_x"] > -10000]
        profile.plot([r["deck_x"] for r in near], [r["height"] for r in near], "-", color=c, label=n)
        t_end = rs[-1]["t"]
        last = [r for r in rs if r["t"] > t_end - 40]
        flare.plot([r["t"] - t_end for r in last], [r["height"] for r in last], "-", color=c, label=f"{n}: height")
        flare.plot([r["t"] - t_end for r in last], [r["sink"] * 10 for r in last], "--", color=c, lw=0.8)
    ground.set_xlabel("Zg, m")
    ground.set_ylabel("Xg, m")
    ground.set_title("on the ground: the ship moves (x: the deck at each touchdown)")
    ground.set_aspect("equal", adjustable="datalim")
    ground.grid(True)
    ground.legend(fontsize=8)
    deck.axvline(0, color="k", lw=1)
    deck.axhline(a.along_limit, color="k", ls=":", lw=1, label="X_r (joined before it)")
    deck.set_xlabel("Z, m (right of the line)")
    deck.set_ylabel("X, m (along the line, touchdown point 0)")
    deck.set_title("relative to the moving deck")
    deck.set_aspect("equal", adjustable="datalim")
    deck.grid(True)
    deck.legend(fontsize=8)
    xs = [-10000, 0]
    profile.plot(xs, [-x * math.tan(math.radians(3)) for x in xs], "k:", lw=1, label="3° glideslope (at the CG)")
    profile.set_xlabel("X, m (deck axes)")
    profile.set_ylabel("main-gear height, m")
    profile.set_title("the approach to the deck")
    profile.grid(True)
    profile.legend(fontsize=8)
    flare.set_xlabel("t − touchdown, s")
    flare.set_ylabel("gear height, m (solid); 10 × sink rate, m/s (dashed)")
    flare.set_title("the last 40 s: flare and touchdown")
    flare.grid(True)
    flare.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()

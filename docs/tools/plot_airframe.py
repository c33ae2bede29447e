#!/usr/bin/env python3
"""Plots of the flight-physics validation (docs/validation-airframe.md, docs/atmosphere.md).

Reads run folders written by `landsim run` and the eigenvalue CSV of `landsim trim --modes-csv`;
writes PNGs. `make docs-plots` runs everything this needs.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "libs", "python"))
import landsim  # noqa: E402  (libs/python/landsim, docs/python.md)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DEG = 180.0 / math.pi
FT = 0.3048
KT = 1852.0 / 3600.0

# Caughey (2011) §5.2–5.3, the Boeing 747 at NASA CR-2144 condition 2: the published roots.
CAUGHEY_ROOTS = [(-0.5515, 0.6880), (-0.00178, 0.1339), (-0.08066, 0.7433), (-1.2308, 0.0), (-0.04641, 0.0)]


def read_run(folder):
    frames = landsim.load_run(folder).vehicle(1).frames
    return {k: frames[k].to_numpy() for k in frames.columns}


def approach(run, out):
    r = read_run(run)
    fig, ax = plt.subplots(2, 2, figsize=(11, 7))
    x = r["Xg"]
    ax[0, 0].plot(x, r["Yg"], label="centre of gravity")
    ax[0, 0].plot(x, r["gear_height"], label="main gear")
    ax[0, 0].plot(x, np.maximum(-x * math.tan(3 / DEG), 0), "k--", lw=0.8, label="3° glideslope to the aim point")
    ax[0, 0].set(xlabel="Xg, m", ylabel="height, m", title="side view")
    ax[0, 0].legend()
    ax[0, 1].plot(r["t"], r["airspeed"])
    ax[0, 1].set(xlabel="t, s", ylabel="airspeed, m/s", title="airspeed")
    ax[1, 0].plot(r["t"], r["alpha"] * DEG, label="α")
    ax[1, 0].plot(r["t"], r["theta"] * DEG, label="ϑ")
    ax[1, 0].set(xlabel="t, s", ylabel="deg", title="angle of attack and pitch")
    ax[1, 0].legend()
    ax[1, 1].plot(r["t"], -r["climb_rate"])
    ax[1, 1].axhline(3.05, color="r", lw=0.8, ls="--", label="structural limit 3.05 m/s")
    ax[1, 1].set(xlabel="t, s", ylabel="m/s", title="sink rate (no flare: trim controls)")
    ax[1, 1].legend()
    fig.suptitle("Default scenario: trimmed 3° approach, landing flaps, 5 m/s headwind")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "approach_default.png"), dpi=110)


def h1(run_trim, run_seed, out):
    a, b = read_run(run_trim), read_run(run_seed)
    fig, ax = plt.subplots(2, 2, figsize=(11, 7))
    for r, label in ((a, "our trim elevator (h1.yaml)"), (b, "the seed's elevator (h1_seed_elevator.yaml)")):
        ax[0, 0].plot(r["t"], r["Yg"], label=label)
        ax[0, 1].plot(r["t"], r["airspeed"], label=label)
        ax[1, 0].plot(r["t"], r["alpha"] * DEG, label=label)
        ax[1, 1].plot(r["t"], r["ny"], label=label)
    ax[1, 0].axhline(15, color="r", lw=0.8, ls="--", label="validity limit α = 15°")
    ax[0, 0].set(xlabel="t, s", ylabel="height, m", title="height")
    ax[0, 1].set(xlabel="t, s", ylabel="m/s", title="airspeed")
    ax[1, 0].set(xlabel="t, s", ylabel="deg", title="angle of attack")
    ax[1, 1].set(xlabel="t, s", ylabel="ny", title="normal load factor")
    ax[1, 0].legend(fontsize=8)
    ax[0, 0].legend(fontsize=8)
    fig.suptitle("Seed point H1 ([A] Table 1), open loop")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "h1_open_loop.png"), dpi=110)


def poles(modes_csv, out):
    with open(modes_csv) as f:
        rows = list(csv.DictReader(f))
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for a, zoom in ((ax[0], False), (ax[1], True)):
        for block, marker in (("longitudinal", "o"), ("lateral", "s")):
            pts = [(float(r["real"]), float(r["imag"])) for r in rows if r["block"] == block]
            a.plot([p[0] for p in pts], [p[1] for p in pts], marker, mfc="none", ms=9, label=f"ours, {block}")
        ref = [(re, im) for re, im in CAUGHEY_ROOTS] + [(re, -im) for re, im in CAUGHEY_ROOTS if im]
        a.plot([p[0] for p in ref], [p[1] for p in ref], "k+", ms=9, label="Caughey 2011 (published)")
        a.axvline(0, color="k", lw=0.5)
        a.axhline(0, color="k", lw=0.5)
        a.set(xlabel="Re λ, 1/s", ylabel="Im λ, rad/s")
        if zoom:
            a.set(xlim=(-0.1, 0.01), ylim=(-0.2, 0.2), title="phugoid and spiral (zoom)")
        else:
            a.set(title="all modes")
            a.legend(fontsize=8)
    fig.suptitle("Boeing 747, CR-2144 condition 2: modes of our linearized 12-state model")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "poles_condition2.png"), dpi=110)


def dryden_psd(omega, sigma, length, speed, longitudinal):
    """One-sided MIL-F-8785C Dryden PSD in temporal frequency ω (rad/s) along a path flown at `speed`."""
    big_omega = omega / speed
    lo = length * big_omega
    if longitudinal:
        phi = sigma**2 * 2 * length / math.pi / (1 + lo**2)
    else:
        phi = sigma**2 * length / math.pi * (1 + 3 * lo**2) / (1 + lo**2) ** 2
    return phi / speed


def turbulence(run, out):
    r = read_run(run)
    t = r["t"]
    dt = t[1] - t[0]
    fig, ax = plt.subplots(2, 1, figsize=(11, 7))
    for k, label in (("wind_x", "X (along the runway)"), ("wind_y", "Y (vertical)"), ("wind_z", "Z (across)")):
        ax[0].plot(t, r[k], label=label, lw=0.8)
    ax[0].set(xlabel="t, s", ylabel="m/s", title="wind at the aircraft (mean 10 kt from the left + turbulence)")
    ax[0].legend(fontsize=8)
    # Periodogram of the vertical gust (Welch-like averaging over segments) against the Dryden PSD at the
    # mean height; the aircraft descends open loop, so this is an indication, not a test (the test is the
    # correlation check in tests/unit/atmosphere/test_dryden.cpp).
    w = r["wind_y"] - r["wind_y"].mean()
    seg = 2048
    specs = []
    for s in range(0, len(w) - seg + 1, seg // 2):
        x = w[s : s + seg] * np.hanning(seg)
        specs.append(np.abs(np.fft.rfft(x)) ** 2 / (np.sum(np.hanning(seg) ** 2)) * dt / math.pi)
    omega = 2 * math.pi * np.fft.rfftfreq(seg, dt)
    ax[1].loglog(omega[1:], np.mean(specs, axis=0)[1:], lw=0.8, label="recorded vertical gust")
    h = r["Yg"].mean()
    speed = r["airspeed"].mean()
    w20 = 30 * KT
    sigma_w, length_w = 0.1 * w20, max(h, 10 * FT)
    ax[1].loglog(omega[1:], dryden_psd(omega[1:], sigma_w, length_w, speed, False), "k--",
                 label=f"Dryden vertical, h = {h:.0f} m, V = {speed:.0f} m/s")
    ax[1].set(xlabel="ω, rad/s", ylabel="Φ_w, (m/s)²/(rad/s)", title="spectrum of the vertical gust")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "turbulence.png"), dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--runs", required=True, help="folder holding the run folders default, h1, h1_seed, turbulence")
    p.add_argument("--modes", required=True, help="eigenvalue CSV from landsim trim --modes-csv")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    approach(os.path.join(a.runs, "default"), a.out)
    h1(os.path.join(a.runs, "h1"), os.path.join(a.runs, "h1_seed"), a.out)
    poles(a.modes, a.out)
    turbulence(os.path.join(a.runs, "turbulence"), a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""docs/specification.md §14: redraws [S] Figs. 2-7 for docs/guidance.md from the CSV of `guidance_figures CSV_DIR`.

Usage: /usr/bin/python3 docs/tools/plot_guidance.py CSV_DIR [IMG_DIR=docs/img]
"""
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REGIONS = ["Omega-+", "Omega+-", "Omega-0+", "Omega+0-", "Omega+0+", "Omega-0-", "Omega0+", "Omega0-"]
LABEL = {r: r.replace("Omega", "Ω").replace("-", "−") for r in REGIONS}


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def broken(psi, other):
    """Breaks a curve where the wrapped heading jumps by 2π."""
    psi, other = list(psi), list(other)
    xs, ys = [psi[0]], [other[0]]
    for a, b, o in zip(psi, psi[1:], other[1:]):
        if abs(b - a) > math.pi:
            xs.append(math.nan)
            ys.append(math.nan)
        xs.append(b)
        ys.append(o)
    return xs, ys


def examples(rows, img):
    runs = defaultdict(list)
    for r in rows:
        runs[(int(r["example"]), r["program"])].append(r)
    for kind, fname in (("phase", "guidance_phase_plane.png"), ("top", "guidance_top_view.png")):
        fig, axes = plt.subplots(1, 2, figsize=(12, 5))
        for ax, group, title in ((axes[0], (1, 2, 3), "final turn right (Figs. 3, 4)"),
                                 (axes[1], (4, 5, 6), "final turn left (Figs. 5, 6)")):
            for e, colour in zip(group, ("C0", "C1", "C2")):
                for prog, style in (("table", "-"), ("global", "--")):
                    rs = runs[(e, prog)]
                    z = [float(r["z"]) for r in rs]
                    psi = [float(r["psi"]) for r in rs]
                    x = [float(r["x"]) for r in rs]
                    label = f"ex. {e} {prog} {LABEL[rs[0]['region']]}"
                    if kind == "phase":
                        ax.plot(*broken(psi, z), style, color=colour, label=label)
                        ax.plot(psi[0], z[0], "o", color=colour)
                    else:
                        ax.plot(z, x, style, color=colour, label=label)
                        ax.plot(z[0], x[0], "o", color=colour)
            if kind == "phase":
                ax.set_xlabel("ψ, rad")
                ax.set_ylabel("z")
            else:
                ax.set_xlabel("z (right of the line)")
                ax.set_ylabel("x (along the line)")
                ax.axvline(0, color="k", lw=0.8)
                ax.set_aspect("equal", adjustable="datalim")
            ax.set_title(title + ": solid = Table 1, dashed = global")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(f"{img}/{fname}", dpi=110)
        plt.close(fig)


def regions(rows, img):
    z = np.array([float(r["z0"]) for r in rows])
    psi = np.array([float(r["psi0"]) for r in rows])
    nz, npsi = len(set(z)), len(set(psi))
    shape = (nz, npsi)
    code = {r: i for i, r in enumerate(REGIONS + ["none"])}
    table = np.array([code[r["table_region"]] for r in rows]).reshape(shape)
    glob = np.array([code[r["global_region"]] for r in rows]).reshape(shape)
    loss = (np.array([float(r["table_time"]) for r in rows]) - np.array([float(r["global_time"]) for r in rows]))
    loss = loss.reshape(shape)
    extent = [psi.min(), psi.max(), z.min(), z.max()]
    fig, axes = plt.subplots(1, 3, figsize=(17, 5))
    cmap = plt.get_cmap("tab10", len(code))
    for ax, data, title in ((axes[0], table, "Table 1 regions (Fig. 2)"), (axes[1], glob, "global minimum-time structure")):
        ax.imshow(data, origin="lower", extent=extent, aspect="auto", cmap=cmap, vmin=-0.5, vmax=len(code) - 0.5,
                  interpolation="nearest")
        for r, i in code.items():
            if (data == i).any() and r != "none":
                zz, pp = np.nonzero(data == i)
                ax.text(psi.min() + (psi.max() - psi.min()) * pp.mean() / npsi, z.min() + (z.max() - z.min()) * zz.mean() / nz,
                        LABEL[r], ha="center", va="center", fontsize=9, color="k",
                        bbox=dict(fc="w", alpha=0.6, lw=0))
        ax.set_xlabel("ψ0, rad")
        ax.set_ylabel("z0")
        ax.set_title(title)
    im = axes[2].imshow(loss, origin="lower", extent=extent, aspect="auto", cmap="magma_r", interpolation="nearest")
    fig.colorbar(im, ax=axes[2], label="τ_m(Table 1) − τ_m(global)")
    axes[2].set_xlabel("ψ0, rad")
    axes[2].set_ylabel("z0")
    axes[2].set_title("time lost by the Table 1 program")
    fig.tight_layout()
    fig.savefig(f"{img}/guidance_regions.png", dpi=110)
    plt.close(fig)


def ground_track(rows, img):
    fig, ax = plt.subplots(figsize=(7, 7))
    for prog, style in (("table", "-"), ("global", "--")):
        rs = [r for r in rows if r["program"] == prog]
        ax.plot([float(r["aircraft_east"]) for r in rs], [float(r["aircraft_north"]) for r in rs], style,
                label=f"aircraft, {prog} program")
        if prog == "table":
            ax.plot([float(r["ship_east"]) for r in rs], [float(r["ship_north"]) for r in rs], "k-", lw=3,
                    label="ship")
    ax.set_xlabel("east, m")
    ax.set_ylabel("north, m")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("Example 5 on the ground (Fig. 7)")
    fig.tight_layout()
    fig.savefig(f"{img}/guidance_ground_track.png", dpi=110)
    plt.close(fig)


def main():
    src = sys.argv[1]
    img = sys.argv[2] if len(sys.argv) > 2 else "docs/img"
    examples(read(f"{src}/guidance_examples.csv"), img)
    regions(read(f"{src}/guidance_regions.csv"), img)
    ground_track(read(f"{src}/guidance_ground_track.csv"), img)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""How the cost of a shared world grows with its vehicles (docs/performance.md "Many vehicles"): the table that
`tests/bench/many_vehicles.sh BUILD SECONDS COUNTS TABLE.csv` writes, as two panels — the frame's wall time,
distributed and in one process, and each process's CPU per vehicle-frame of the distributed run."""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def per_process(text):
    """'plant 12.3;recorder 4.5' → {'plant': 12.3, 'recorder': 4.5}"""
    out = {}
    for item in text.split(";"):
        name, value = item.rsplit(" ", 1)
        out[name] = float(value)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--table", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    with open(a.table) as f:
        rows = list(csv.DictReader(f))
    n = [int(r["vehicles"]) for r in rows]
    fig, (frame, cpu) = plt.subplots(1, 2, figsize=(13, 5))
    frame.loglog(n, [float(r["distributed_frame_us"]) for r in rows], "o-", label="distributed (every service a process)")
    frame.loglog(n, [float(r["in_process_frame_us"]) for r in rows], "s--", label="in one process")
    frame.loglog(n, [10000.0] * len(n), "k:", lw=0.8, label="real time (10 ms a frame)")
    frame.set_xlabel("vehicles in the world")
    frame.set_ylabel("wall time a frame, µs")
    frame.set_title("the frame")
    frame.grid(alpha=0.3, which="both")
    frame.legend()
    processes = [per_process(r["cpu_us_per_vehicle_frame"]) for r in rows]
    for name in processes[-1]:
        cpu.loglog(n, [p.get(name, float("nan")) for p in processes], "o-", label=name)
    cpu.set_xlabel("vehicles in the world")
    cpu.set_ylabel("CPU per vehicle-frame, µs")
    cpu.set_title("distributed: each process's CPU per vehicle and frame")
    cpu.grid(alpha=0.3, which="both")
    cpu.legend(fontsize=8)
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()

"""The approach of every vehicle of a run (docs/python.md): side view against the glideslope, top view against the
localizer, and the controls flown, one line a vehicle."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def plot_approach(run, path=None, glideslope_deg=3.0):
    """A figure of the run's approaches; written to `path` (PNG) when given. The glideslope is drawn through the aim
    point, X = 0 at the runway's height (SPEC §3), at `glideslope_deg`."""
    fig, (side, top, ctl) = plt.subplots(3, 1, figsize=(9, 10), constrained_layout=True)
    x_min = 0.0
    for v in run.vehicles.values():
        f = v.frames
        side.plot(f["Xg"], f["Yg"], label=v.name)
        top.plot(f["Xg"], f["Zg"], label=v.name)
        ctl.plot(f["t"], [math.degrees(b) for b in f["dB"]], label=f"{v.name}: elevator dB")
        x_min = min(x_min, float(f["Xg"].min()))
    side.plot([x_min, 0.0], [-x_min * math.tan(math.radians(glideslope_deg)), 0.0], "k--", lw=0.8,
              label=f"glideslope {glideslope_deg:g}°")
    side.set(xlabel="X, m", ylabel="height Yg, m", title="side view")
    top.axhline(0.0, color="k", ls="--", lw=0.8, label="localizer")
    top.set(xlabel="X, m", ylabel="Z, m", title="top view")
    ctl.set(xlabel="t, s", ylabel="dB, deg", title="elevator")
    for a in (side, top, ctl):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    if path:
        fig.savefig(path, dpi=110)
    return fig

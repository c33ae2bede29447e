"""The approach of every vehicle of a run (docs/python.md): side view against the glideslope, top view against the
localizer, and the controls flown, one line a vehicle."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def glideslope_of(run, default=3.0):
    """The run's glide path angle, degrees (summary.json's `glideslope_deg`; `default` for a run without one)."""
    return (run.summary or {}).get("glideslope_deg", default)


def draw_views(side, top, run, glideslope_deg):
    """Every vehicle's side view against the glideslope (through the aim point, X = 0 at the runway's height,
    docs/specification.md §3) and top view against the localizer, one line a vehicle."""
    x_min = 0.0
    for v in run.vehicles.values():
        side.plot(v.frames["Xg"], v.frames["Yg"], label=v.name)
        top.plot(v.frames["Xg"], v.frames["Zg"], label=v.name)
        x_min = min(x_min, float(v.frames["Xg"].min()))
    side.plot([x_min, 0.0], [-x_min * math.tan(math.radians(glideslope_deg)), 0.0], "k--", lw=0.8,
              label=f"glideslope {glideslope_deg:g}°")
    side.set(xlabel="X, m", ylabel="height Yg, m", title="side view (aim point at X = 0)")
    top.axhline(0.0, color="k", ls="--", lw=0.8, label="localizer")
    top.set(xlabel="X, m", ylabel="Z, m", title="top view")


def plot_approach(run, path=None, glideslope_deg=None):
    """A figure of the run's approaches (draw_views) and elevators; written to `path` (PNG) when given. The glide
    path angle is the run's unless given."""
    fig, (side, top, ctl) = plt.subplots(3, 1, figsize=(9, 10), constrained_layout=True)
    draw_views(side, top, run, glideslope_of(run) if glideslope_deg is None else glideslope_deg)
    for v in run.vehicles.values():
        ctl.plot(v.frames["t"], [math.degrees(b) for b in v.frames["dB"]], label=f"{v.name}: elevator dB")
    ctl.set(xlabel="t, s", ylabel="dB, deg", title="elevator")
    for a in (side, top, ctl):
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    if path:
        fig.savefig(path, dpi=110)
    return fig

"""A run's report (issue 16, docs/python.md "Report"): report.html in the run folder with PNG figures of every
vehicle side by side — side view against the glideslope, top view against the localizer, the deviations from the
path in metres, attitude, controls with the takeovers marked, the touchdown points on the runway with the tolerance
box — and the summary's table. `landsim report DIR` and `python3 -m landsim report DIR` make it."""
import html
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .plot import draw_views, glideslope_of  # noqa: E402
from .run import load_run  # noqa: E402

DEG = 180.0 / math.pi


def _figure(rows, title):
    fig, axes = plt.subplots(rows, 1, figsize=(10, 3.4 * rows), constrained_layout=True, squeeze=False)
    fig.suptitle(title)
    return fig, [a[0] for a in axes]


def _finish(fig, axes, path):
    for a in axes:
        a.grid(True, alpha=0.3)
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=7)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _takeovers(run, vehicle_id):
    events = run.topics.get("events")
    if events is None:
        return []
    rows = events[(events["vehicle"] == vehicle_id) & (events["kind"] == "takeover")]
    return list(rows["t"])


def engaged_spans(run, vehicle_id, source="pilot"):
    """The [t_from, t_to) spans in which `source` flew the vehicle: the plant's arbitration, vehicle_state's `engaged`
    (a distributed run's; an in-process run has no topic files, and no spans)."""
    states = run.topics.get("vehicle_state")
    if states is None:
        return []
    rows = states[(states["vehicle"] == vehicle_id) & (states["step"] >= 0)].sort_values("step")
    spans, start = [], None
    for t, engaged in zip(rows["t"], rows["engaged"]):
        if engaged == source and start is None:
            start = t
        elif engaged != source and start is not None:
            spans.append((start, t))
            start = None
    if start is not None:
        spans.append((start, float(rows["t"].iloc[-1])))
    return spans


def figures(run, out):
    """The report's PNGs in `out`; returns [(file name, caption)]."""
    summary = run.summary or {}
    slope = glideslope_of(run)
    made = []
    fig, (side, top) = _figure(2, "approach")
    draw_views(side, top, run, slope)
    _finish(fig, [side, top], os.path.join(out, "report_approach.png"))
    made.append(("report_approach.png", "Side view against the glideslope and top view against the localizer."))

    fig, (dh, dz, gs, loc) = _figure(4, "deviations from the path")
    for v in run.vehicles.values():
        f = v.frames
        on_path = [-x * math.tan(slope / DEG) for x in f["Xg"]]
        dh.plot(f["t"], f["Yg"] - on_path, label=v.name)
        dz.plot(f["t"], f["Zg"], label=v.name)
        if "glideslope_ddm" in f:  # a run folder from before the DDM columns has none
            gs.plot(f["t"], f["glideslope_ddm"], label=v.name)
            loc.plot(f["t"], f["localizer_ddm"], label=v.name)
    dh.set(xlabel="t, s", ylabel="height above the glideslope, m")
    dz.set(xlabel="t, s", ylabel="Z, m (right of the centreline)")
    gs.set(xlabel="t, s", ylabel="glideslope, DDM (above +)")
    loc.set(xlabel="t, s", ylabel="localizer, DDM (right +)")
    _finish(fig, [dh, dz, gs, loc], os.path.join(out, "report_deviations.png"))
    made.append(("report_deviations.png", "Height above the glideslope's straight line and lateral offset, metres; the "
                                          "deviations in DDM from the ILS as received (vehicle_N.csv's localizer_ddm, "
                                          "glideslope_ddm: libs/nav, saturated beyond the linear zone; none on a deck)."))

    fig, (pitch, bank) = _figure(2, "attitude")
    for v in run.vehicles.values():
        pitch.plot(v.frames["t"], v.frames["theta"] * DEG, label=v.name)
        bank.plot(v.frames["t"], v.frames["gamma"] * DEG, label=v.name)
    pitch.set(xlabel="t, s", ylabel="pitch ϑ, deg")
    bank.set(xlabel="t, s", ylabel="bank γ, deg")
    _finish(fig, [pitch, bank], os.path.join(out, "report_attitude.png"))
    made.append(("report_attitude.png", "Pitch and bank."))

    fig, axes = _figure(4, "controls flown (shaded: the pilot flies; dotted lines: a takeover)")
    names = {"dT": "throttle dT", "dB": "elevator dB, deg", "dA": "aileron dA, deg", "dH": "rudder dH, deg"}
    for i, v in enumerate(run.vehicles.values()):
        for a, (column, label) in zip(axes, names.items()):
            scale = 1.0 if column == "dT" else DEG
            a.plot(v.frames["t"], v.frames[column] * scale, color=f"C{i}", label=v.name)
            a.set(xlabel="t, s", ylabel=label)
            for t in _takeovers(run, v.id):
                a.axvline(t, color=f"C{i}", ls=":", lw=1)
            for t0, t1 in engaged_spans(run, v.id):
                a.axvspan(t0, t1, color=f"C{i}", alpha=0.08, lw=0)
    _finish(fig, axes, os.path.join(out, "report_controls.png"))
    made.append(("report_controls.png", "Throttle and surfaces as flown, the spans the pilot flies shaded (the engaged "
                                        "source of vehicle_state, a distributed run's), each takeover's moment dotted."))

    tol = summary.get("touchdown_tolerances")
    landed = [v for v in summary.get("vehicles", []) if v.get("end") == "touchdown"]
    if tol and landed:
        fig, (runway,) = _figure(1, "touchdown points")
        t0 = tol["threshold_x_m"]
        runway.add_patch(plt.Rectangle((t0, -22.5), 3000.0, 45.0, color="0.85", label="runway (drawn 45 m wide)"))
        box = (t0 + tol["min_past_threshold_m"], -tol["max_lateral_m"])
        runway.add_patch(plt.Rectangle(box, tol["max_past_threshold_m"] - tol["min_past_threshold_m"],
                                       2 * tol["max_lateral_m"], fill=False, ec="g", lw=1.5, label="tolerance box"))
        for i, v in enumerate(landed):
            marker = "o" if v.get("within_tolerances") else "x"
            runway.plot(v["x_m"], v["z_m"], marker, color=f"C{i}", ms=9,
                        label=f"{v['name']}: {'within' if v.get('within_tolerances') else 'OUTSIDE'}")
        runway.axvline(t0, color="k", lw=1, label="threshold")
        runway.set(xlabel="X, m", ylabel="Z, m", xlim=(t0 - 200, t0 + 1500), ylim=(-60, 60))
        _finish(fig, [runway], os.path.join(out, "report_touchdown.png"))
        made.append(("report_touchdown.png", "Touchdown points on the runway with the tolerance box (docs/specification.md §15)."))
    return made


def _table(summary):
    columns = [("name", "vehicle"), ("end", "end"), ("t_s", "t, s"), ("past_threshold_m", "past threshold, m"),
               ("lateral_m", "lateral, m"), ("sink_rate_mps", "sink, m/s"), ("pitch_deg", "pitch, deg"),
               ("bank_deg", "bank, deg"), ("within_tolerances", "within tolerances")]
    head = "".join(f"<th>{html.escape(label)}</th>" for _, label in columns) + "<th>violations</th>"
    rows = []
    for v in summary.get("vehicles", []):
        cells = []
        for key, _ in columns:
            value = v.get(key)
            text = "—" if value is None else f"{value:.2f}" if isinstance(value, float) else str(value)
            cells.append(f"<td>{html.escape(text)}</td>")
        cells.append(f"<td>{html.escape('; '.join(v.get('violations', [])))}</td>")
        rows.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table><tr>{head}</tr>{''.join(rows)}</table>"


def write_report(folder):
    """report.html and its PNGs in the run folder; returns the report's path."""
    run = load_run(folder)
    made = figures(run, folder)
    summary = run.summary or {}
    title = f"landsim run: {os.path.basename(os.path.abspath(folder))}"
    facts = (f"scenario {run.manifest.get('scenario', '?')}, {run.manifest.get('mode', '?')}, "
             f"landsim {run.manifest.get('landsim', '?')} ({run.manifest.get('commit', '?')}); "
             + (f"{summary['sim_time_s']:.1f} s flown in {summary['wall_time_s']:.2f} s"
                if summary else "the run did not finish (no summary.json)"))
    images = "".join(f'<figure><img src="{html.escape(name)}" alt="{html.escape(caption)}">'
                     f"<figcaption>{html.escape(caption)}</figcaption></figure>" for name, caption in made)
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:3px 8px}}
img{{max-width:100%}}figure{{margin:1em 0}}</style></head>
<body><h1>{html.escape(title)}</h1><p>{html.escape(facts)}</p>{_table(summary)}{images}
<script>/* for a headless browser's check: how many images there are and how many loaded */
window.addEventListener("load", () => {{ const all = Array.from(document.images);
  document.body.dataset.images = all.length;
  document.body.dataset.loaded = all.filter(i => i.complete && i.naturalWidth > 0).length; }});</script></body></html>
"""
    path = os.path.join(folder, "report.html")
    with open(path + ".partial", "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(path + ".partial", path)
    return path


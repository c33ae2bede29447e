"""The HTML report of a campaign (docs/campaigns.md "Tables and report"): reads DIR/campaign.db (load_campaign) and writes
DIR/report.html with its PNGs in DIR/report/ — the summary per variant against AC 120-28D's requirements, the runs'
statuses, the touchdown footprint over the runway with the limit box, histograms of sink rate, longitudinal and
lateral touchdown with the limits and the fitted normal (variants side by side), and the dispersed values' ranges.

The quantities it draws are found by the runs table's schema (campaign.db's `columns`: each column's quantity, unit and
label), not by their columns' names or places.

Usage: python3 -m landsim.campaign_report DIR (`landsim campaign` runs it). Debian's Python with python3-matplotlib,
numpy and pandas (deploy/install-deps). Exit 0 when written; 2 with one line on stderr naming what is wrong (no DIR,
no database, a table missing)."""
import html
import math
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .campaign import load_campaign

# The touchdown figures of docs/specification.md §15 that the report draws, by the quantity the schema says a column
# holds.
HISTOGRAMS = ["touchdown.sink_rate", "touchdown.past_threshold", "touchdown.lateral"]
FOOTPRINT = ("touchdown.past_threshold", "touchdown.lateral")
RUNWAY_WIDTH_M = 45.0  # 150 ft, the runway AC 120-28D's lateral limit assumes
STATUSES = ["landed", "end_time", "diverged", "refused"]


class ReportError(Exception):
    """Bad input: printed as one line, exit 2."""


def quoted(identifier):
    return '"' + identifier.replace('"', '""') + '"'


def open_campaign(folder):
    if not os.path.isdir(folder):
        raise ReportError(f"{folder}: no such folder")
    path = os.path.join(folder, "campaign.db")
    if not os.path.isfile(path):
        raise ReportError(f"{path}: no such file (run `landsim campaign --collect {folder}` first)")
    try:
        return load_campaign(folder), path
    except KeyError as e:
        raise ReportError(e.args[0])
    except (sqlite3.DatabaseError, ValueError) as e:  # pandas wraps SQLite's errors
        raise ReportError(f"{path}: {e.__cause__ or e}")


def records(frame):
    """A DataFrame's rows as dicts of Python values, SQLite's NULL as None."""
    return frame.astype(object).where(frame.notna(), None).to_dict("records")


def axis_label(column):
    """'sink rate at touchdown, m/s' from the schema's row of a column."""
    unit = column["unit"]
    return column["label"] + (f", {unit}" if unit and unit != "1" else "")


def variants_of(runs):
    seen = []
    for r in runs:
        if r["variant"] not in seen:
            seen.append(r["variant"])
    return seen


def landed_values(runs, variant, column):
    return np.array([r[column] for r in runs if r["variant"] == variant and r["status"] == "landed"
                     and isinstance(r.get(column), (int, float))], dtype=float)


def limit_lines(limits, column):
    """The limits drawn on a column's axis: [(value, label)] from the `limits` rows that judge it."""
    lines = []
    for lim in limits:
        if lim["column"] != column:
            continue
        side = str(lim["side"] or "").lower()
        for key, wanted in (("limit_low", ("below", "outside")), ("limit_high", ("above", "outside"))):
            value = lim[key]
            known_side = any(w in side for w in ("above", "below", "outside"))
            if value is not None and (not known_side or any(w in side for w in wanted)):
                lines.append((float(value), lim["criterion"]))
    return lines


def colours(variants):
    cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {v: cycle[i % len(cycle)] for i, v in enumerate(variants)}


def footprint(runs, limits, variants, columns, out):
    along, across = columns
    fig, ax = plt.subplots(figsize=(11, 4.2))
    longitudinal = limit_lines(limits, along["name"])
    lateral = limit_lines(limits, across["name"])
    xs = [v for v in (landed_values(runs, var, along["name"]) for var in variants) if v.size]
    far = max([x for x, _ in longitudinal] + [float(np.max(v)) for v in xs] + [900.0])
    near = min([0.0] + [float(np.min(v)) for v in xs])
    runway_end = far * 1.25
    ax.add_patch(patches.Rectangle((0, -RUNWAY_WIDTH_M / 2), runway_end, RUNWAY_WIDTH_M, color="0.82", zorder=0))
    ax.plot([0, runway_end], [0, 0], color="white", lw=1.5, ls=(0, (8, 6)), zorder=1)
    ax.plot([0, 0], [-RUNWAY_WIDTH_M / 2, RUNWAY_WIDTH_M / 2], color="k", lw=2.5, zorder=1)
    ax.annotate("threshold", (0, RUNWAY_WIDTH_M / 2), textcoords="offset points", xytext=(3, 3), fontsize=8)
    if longitudinal and lateral:
        x0 = min(x for x, _ in longitudinal) if len(longitudinal) > 1 else 0.0
        x1 = max(x for x, _ in longitudinal)
        y0, y1 = min(y for y, _ in lateral), max(y for y, _ in lateral)
        if len(lateral) == 1:
            y0, y1 = -abs(y1), abs(y1)
        ax.add_patch(patches.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="crimson", lw=1.5, ls="--",
                                       zorder=2, label="touchdown limits"))
    for var in variants:
        sel = [r for r in runs if r["variant"] == var and r["status"] == "landed"
               and r.get(along["name"]) is not None and r.get(across["name"]) is not None]
        ax.scatter([r[along["name"]] for r in sel], [r[across["name"]] for r in sel], s=12, alpha=0.75,
                   color=colours(variants)[var], zorder=3, label=f"{var} ({len(sel)} landed)")
    ax.set_xlim(min(near, 0.0) - 0.05 * runway_end, runway_end)
    ylim = max([RUNWAY_WIDTH_M * 0.75] + [abs(y) * 1.2 for y, _ in lateral])
    ax.set_ylim(ylim, -ylim)  # positive right is down: the view from above, landing to the right
    ax.set(xlabel=axis_label(along), ylabel=axis_label(across), title="touchdown footprint over the runway")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def histogram(runs, limits, variants, column, label, out):
    fig, axes = plt.subplots(1, len(variants), figsize=(max(4.0, 3.6 * len(variants)), 3.4), sharex=True,
                             squeeze=False)
    lines = limit_lines(limits, column)
    values = {v: landed_values(runs, v, column) for v in variants}
    everything = np.concatenate([x for x in values.values() if x.size] + [np.array([x for x, _ in lines])])
    span = (float(np.min(everything)), float(np.max(everything))) if everything.size else (0.0, 1.0)
    if span[1] - span[0] <= 0:
        span = (span[0] - 1.0, span[1] + 1.0)
    pad = 0.05 * (span[1] - span[0])
    edges = np.linspace(span[0] - pad, span[1] + pad, 31)
    for ax, var in zip(axes[0], variants):
        x = values[var]
        ax.set_title(f"{var}: no landing" if not x.size else f"{var}: {x.size} landed", fontsize=9)
        ax.set_xlabel(label, fontsize=8)
        ax.grid(True, lw=0.3)
        for value, criterion in lines:
            ax.axvline(value, color="crimson", lw=1.2, ls="--")
            ax.annotate(criterion, (value, 1), xycoords=("data", "axes fraction"), fontsize=7, rotation=90,
                        va="top", ha="right", color="crimson")
        if not x.size:
            ax.text(0.5, 0.5, "no landing", transform=ax.transAxes, ha="center", va="center", color="0.4")
            continue
        ax.hist(x, bins=edges, color=colours(variants)[var], alpha=0.8)
        if x.size >= 2 and np.std(x, ddof=1) > 0:
            mean, sigma = float(np.mean(x)), float(np.std(x, ddof=1))
            grid = np.linspace(edges[0], edges[-1], 300)
            density = np.exp(-0.5 * ((grid - mean) / sigma) ** 2) / (sigma * math.sqrt(2 * math.pi))
            ax.plot(grid, density * x.size * (edges[1] - edges[0]), color="k", lw=1.2)
            ax.set_title(f"{var}: {x.size} landed, fitted normal {mean:.4g} ± {sigma:.3g}", fontsize=9)
    axes[0][0].set_ylabel("landings")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def cell(value, kind="g"):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    if isinstance(value, float):
        return f"{value:.2e}" if kind == "p" else f"{value:.4g}"
    return html.escape(str(value))


def html_table(header, rows, classes=None):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = []
    for i, r in enumerate(rows):
        attribute = f' class="{classes[i]}"' if classes and classes[i] else ""
        body.append(f"<tr{attribute}>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


def summary_section(summary, variants):
    parts = []
    for var in variants:
        rows, classes = [], []
        for s in (s for s in summary if s["variant"] == var):
            meets = s["meets"]
            verdict = "no estimate" if meets is None or s["probability"] is None else (
                "meets" if meets else "does not meet")
            rows.append([cell(s["criterion"]), cell(s["column"]), cell(s["landed"]), cell(s["n"]), cell(s["mean"]),
                         cell(s["sigma"]), cell(s["limit_low"]), cell(s["limit_high"]), cell(s["exceedances"]),
                         cell(s["probability"], "p"),
                         f"{cell(s['probability_lower'], 'p')} … {cell(s['probability_upper'], 'p')}",
                         cell(s["confidence"]), cell(s["required_probability"], "p"), verdict])
            classes.append({"meets": "ok", "does not meet": "bad"}.get(verdict, "none"))
        parts.append(f"<h3>{html.escape(str(var))}</h3>")
        parts.append(html_table(["criterion", "column", "landed", "runs", "mean", "σ", "low", "high",
                                 "counted", "probability", "interval", "confidence", "required", "AC 120-28D"],
                                rows, classes) if rows else "<p>no summary rows</p>")
    return "\n".join(parts)


def status_section(runs, variants):
    rows = []
    for var in variants:
        mine = [r for r in runs if r["variant"] == var]
        counts = [sum(1 for r in mine if r["status"] == s) for s in STATUSES]
        other = len(mine) - sum(counts)
        reasons = {}
        for r in mine:
            if r["status"] != "landed" and r.get("reason"):
                reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
        told = "; ".join(f"{html.escape(str(k))} ({n})" for k, n in sorted(reasons.items(), key=lambda kv: -kv[1])[:5])
        rows.append([cell(var), str(len(mine))] + [str(c) for c in counts] + [str(other), told or "—"])
    return html_table(["variant", "runs"] + STATUSES + ["other", "reasons (most frequent)"], rows)


def dispersion_section(dispersed, runs):
    per_run = {r["run"]: r for r in runs}  # every variant of a run flies the same world
    rows = []
    for key in dispersed:
        values = [r[key] for r in per_run.values() if r[key] is not None]
        numbers = [v for v in values if isinstance(v, (int, float))]
        if numbers and len(numbers) == len(values):
            rows.append([cell(key), str(len(numbers)), cell(float(min(numbers))), cell(float(max(numbers))),
                         cell(float(np.mean(numbers))), cell(float(np.std(numbers, ddof=1)) if len(numbers) > 1
                                                             else None)])
        else:
            choices = sorted({str(v) for v in values})
            rows.append([cell(key), str(len(values)), ", ".join(html.escape(c) for c in choices[:8]) +
                         (" …" if len(choices) > 8 else ""), "", "", ""])
    return html_table(["dispersion", "runs", "min (or the values)", "max", "mean", "σ"], rows) if rows else \
        "<p>nothing dispersed</p>"


STYLE = """body{font-family:sans-serif;margin:1.5em;max-width:1200px}table{border-collapse:collapse;margin:.5em 0 1.2em}
td,th{border:1px solid #bbb;padding:2px 6px;font-size:13px;text-align:right}th{background:#eee}
td:first-child{text-align:left}tr.ok td:last-child{color:#060}tr.bad td:last-child{color:#a00;font-weight:bold}
tr.none td:last-child{color:#777}img{max-width:100%;border:1px solid #ddd;margin:.3em 0}"""


def write_report(folder):
    campaign, path = open_campaign(folder)
    try:
        drawn = [campaign.column(q) for q in HISTOGRAMS]
        along, across = (campaign.column(q) for q in FOOTPRINT)
    except KeyError as e:
        raise ReportError(e.args[0])
    for column in ["run", "variant", "status", "reason"] + [c["name"] for c in drawn]:
        if column not in campaign.runs.columns:
            raise ReportError(f"{path}: table 'runs' has no column '{column}'")
    runs, summary, limits = records(campaign.runs), records(campaign.summary), records(campaign.limits)
    variants = variants_of(runs) or ["(no runs)"]
    images = os.path.join(folder, "report")
    os.makedirs(images, exist_ok=True)
    pictures = [("footprint.png", "Touchdown footprint")]
    footprint(runs, limits, variants, (along, across), os.path.join(images, "footprint.png"))
    for column in drawn:
        name = f"hist_{column['name']}.png"
        label = axis_label(column)
        histogram(runs, limits, variants, column["name"], label, os.path.join(images, name))
        pictures.append((name, label[0].upper() + label[1:]))
    about = html_table(["key", "value"], [[cell(k), cell(v)] for k, v in campaign.info.items()])
    limit_rows = [[cell(lim["criterion"]), cell(lim["column"]), cell(lim["side"]), cell(lim["limit_low"]),
                   cell(lim["limit_high"]), cell(lim["unit"]), cell(lim["required_probability"], "p"),
                   cell(lim["source"])] for lim in limits]
    page = [
        "<!DOCTYPE html>", '<html><head><meta charset="utf-8"><title>Campaign report</title>',
        f"<style>{STYLE}</style></head><body>",
        f"<h1>Campaign report: {html.escape(os.path.basename(os.path.abspath(folder)))}</h1>", about,
        "<h2>Runs</h2>", status_section(runs, variants),
        "<h2>Summary after AC 120-28D</h2>",
        "<p>A normal distribution fitted to each variant's landed runs, extrapolated to each limit; the interval is "
        "the exact one of the noncentral t (docs/campaigns.md). A criterion meets the requirement when the interval's "
        "upper end is not above it.</p>",
        summary_section(summary, variants),
        "<h2>Limits</h2>",
        html_table(["criterion", "column", "side", "low", "high", "unit", "required", "source"], limit_rows),
        "<h2>Touchdown</h2>",
    ]
    page += [f'<h3>{html.escape(title)}</h3><img src="report/{name}" alt="{html.escape(title)}">'
             for name, title in pictures]
    page += ["<h2>Dispersed values</h2>", dispersion_section(campaign.of_role("dispersion"), runs), "</body></html>"]
    with open(os.path.join(folder, "report.html"), "w", encoding="utf-8") as f:
        f.write("\n".join(page) + "\n")
    return os.path.join(folder, "report.html")


def main(argv):
    if len(argv) != 2:
        print("usage: python3 -m landsim.campaign_report DIR (a campaign folder holding campaign.db)", file=sys.stderr)
        return 2
    try:
        print(f"campaign_report: wrote {write_report(argv[1])}")
    except ReportError as e:
        print(f"campaign_report: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

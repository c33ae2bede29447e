#!/usr/bin/python3
"""libs/python/landsim/campaign_report.py (docs/campaigns.md "Tables and report"): a campaign.db of the design's schema,
made here with synthetic numbers — 3 variants × 20 runs, one variant all diverged — gives report.html and its PNGs; a
single run too; a renamed column is found and labelled by the schema (the `columns` table); a bad DIR is refused with
a clear message and a non-zero exit."""
import math
import os
import random
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = os.path.join(HERE, "..", "..", "..", "libs", "python")

DISPERSIONS = ["atmosphere.wind.speed", "atmosphere.wind.direction", "atmosphere.turbulence.seed", "pilot.model"]
FIGURES = ["sink_rate_mps", "past_threshold_m", "lateral_m", "airspeed_mps", "pitch_deg", "bank_deg",
           "heading_error_deg"]
APPROACH = ["touchdown_time_s", "peak_load_factor", "max_glideslope_deviation_m", "max_lateral_deviation_m",
            "bank_limit_exceedances"]
CRITERIA = [  # name, column, side, low, high, unit, required
    ("short", "past_threshold_m", "below", 61.0, None, "m", 1e-6),
    ("long", "past_threshold_m", "above", None, 823.0, "m", 1e-6),
    ("lateral", "lateral_m", "outside", -15.0, 15.0, "m", 1e-6),
    ("sink", "sink_rate_mps", "above", None, 3.05, "m/s", 1e-6),
    ("pitch", "pitch_deg", "outside", 0.0, 11.0, "deg", 1e-6),
    ("bank", "bank_deg", "outside", -6.2, 6.2, "deg", 1e-7),
    ("heading", "heading_error_deg", "outside", -5.0, 5.0, "deg", 1e-6),
]
PASS = ["pass_short", "pass_long", "pass_lateral", "pass_sink", "pass_pitch", "pass_bank", "pass_heading", "pass_all"]
# The schema's quantity, unit and label of the columns the report draws (the rest: their names).
SCHEMA = {"sink_rate_mps": ("touchdown.sink_rate", "m/s", "sink rate at touchdown"),
          "past_threshold_m": ("touchdown.past_threshold", "m", "touchdown past the threshold"),
          "lateral_m": ("touchdown.lateral", "m", "lateral touchdown Zg (positive right)")}


def quoted(name):
    return '"' + name.replace('"', '""') + '"'


def beyond(x, low, high):
    return (low is not None and x < low) or (high is not None and x > high)


def make_campaign(folder, variants, runs, diverged=()):
    """campaign.db with the design's four tables; `diverged` variants never land."""
    rng = random.Random(13)
    db = sqlite3.connect(os.path.join(folder, "campaign.db"))
    columns = ["run INTEGER", "variant TEXT", "seed INTEGER", "status TEXT", "reason TEXT"] + \
              [f"{quoted(d)} REAL" for d in DISPERSIONS[:-1]] + [f"{quoted(DISPERSIONS[-1])} TEXT"] + \
              [f"{c} REAL" for c in FIGURES + APPROACH[:-1]] + [f"{APPROACH[-1]} INTEGER"] + \
              [f"{p} INTEGER" for p in PASS]
    db.execute(f"CREATE TABLE runs ({', '.join(columns)})")
    samples = {v: {c: [] for c in FIGURES} for v in variants}
    for i in range(runs):
        world = [rng.gauss(8, 3), rng.uniform(200, 340), float(rng.randrange(1 << 20)),
                 rng.choice(["compensatory", "precognitive"])]
        for k, v in enumerate(variants):
            if v in diverged:
                row = [i, v, 1000 + i, "diverged", "state not finite at t = 41.2 s"] + world + \
                      [None] * (len(FIGURES) + len(APPROACH) + len(PASS))
            else:
                figures = [rng.gauss(1.2 + 0.2 * k, 0.3), rng.gauss(420 + 40 * k, 90), rng.gauss(0, 3 + k),
                           rng.gauss(70, 1), rng.gauss(6, 1), rng.gauss(0, 1.5), rng.gauss(0, 1)]
                for c, x in zip(FIGURES, figures):
                    samples[v][c].append(x)
                passes = [int(not beyond(figures[FIGURES.index(c[1])], c[3], c[4])) for c in CRITERIA]
                row = [i, v, 1000 + i, "landed", None] + world + figures + \
                      [rng.uniform(90, 110), rng.uniform(1.05, 1.4), rng.uniform(0.5, 3), rng.uniform(0, 2), 0] + \
                      passes + [int(all(passes))]
            db.execute(f"INSERT INTO runs VALUES ({', '.join('?' * len(row))})", row)
    db.execute("CREATE TABLE summary (variant TEXT, criterion TEXT, column TEXT, n INTEGER, landed INTEGER, "
               "mean REAL, sigma REAL, limit_low REAL, limit_high REAL, exceedances INTEGER, probability REAL, "
               "probability_lower REAL, probability_upper REAL, confidence REAL, required_probability REAL, "
               "meets INTEGER)")
    for v in variants:
        for name, column, _, low, high, _, required in CRITERIA:
            x = samples[v][column]
            if len(x) < 2:  # no estimate (exceedance(): n < 2)
                row = [v, name, column, runs, len(x), None, None, low, high, 0, None, 0.0, 1.0, 0.95, required, 0]
            else:
                mean = sum(x) / len(x)
                sigma = (sum((a - mean) ** 2 for a in x) / (len(x) - 1)) ** 0.5
                count = sum(beyond(a, low, high) for a in x)
                p = sum(0.5 * math.erfc(abs(mean - b) / sigma / math.sqrt(2)) for b in (low, high) if b is not None)
                row = [v, name, column, runs, len(x), mean, sigma, low, high, count, p, p / 3, p * 3, 0.95,
                       required, int(p * 3 <= required)]
            db.execute(f"INSERT INTO summary VALUES ({', '.join('?' * len(row))})", row)
    db.execute("CREATE TABLE limits (criterion TEXT, column TEXT, side TEXT, limit_low REAL, limit_high REAL, "
               "unit TEXT, required_probability REAL, source TEXT)")
    for c in CRITERIA:
        db.execute("INSERT INTO limits VALUES (?, ?, ?, ?, ?, ?, ?, ?)", c + ("AC 120-28D App. 3",))
    db.execute("CREATE TABLE columns (name TEXT, role TEXT, quantity TEXT, unit TEXT, label TEXT)")
    schema = [(c, "key", c, "", c) for c in ("run", "variant", "seed", "status", "reason")] + \
             [(d, "dispersion", d, "", d) for d in DISPERSIONS] + \
             [(c, "figure") + SCHEMA.get(c, (c, "", c)) for c in FIGURES + APPROACH] + \
             [(p, "criterion", p, "1", p) for p in PASS]
    db.executemany("INSERT INTO columns VALUES (?, ?, ?, ?, ?)", schema)
    db.execute("CREATE TABLE campaign (key TEXT, value TEXT)")
    for kv in [("file", "deploy/campaigns/test.yaml"), ("base scenario", "deploy/scenarios/autoland.yaml"),
               ("seed", "42"), ("runs", str(runs)), ("variants", ",".join(variants)), ("landsim version", "0.1.0")]:
        db.execute("INSERT INTO campaign VALUES (?, ?)", kv)
    db.commit()
    db.close()


def run_report(folder):
    environment = dict(os.environ, PYTHONPATH=PACKAGE, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run(["/usr/bin/python3", "-m", "landsim.campaign_report", folder], capture_output=True, text=True,
                          timeout=300, env=environment)


def rename_column(folder, old, new):
    """The runs column `old` called `new` wherever the database names it: the runs table, the schema, the limits and
    the summary."""
    db = sqlite3.connect(os.path.join(folder, "campaign.db"))
    db.execute(f"ALTER TABLE runs RENAME COLUMN {quoted(old)} TO {quoted(new)}")
    for table in ("columns",):
        db.execute(f"UPDATE {table} SET name = ? WHERE name = ?", (new, old))
    for table in ("limits", "summary"):
        db.execute(f'UPDATE {table} SET "column" = ? WHERE "column" = ?', (new, old))
    db.commit()
    db.close()


class CampaignReport(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="landsim-report-")
        self.addCleanup(shutil.rmtree, self.folder, ignore_errors=True)

    def expect_report(self, variants):
        done = run_report(self.folder)
        self.assertEqual(done.returncode, 0, done.stderr)
        page_path = os.path.join(self.folder, "report.html")
        self.assertTrue(os.path.isfile(page_path))
        with open(page_path, encoding="utf-8") as f:
            page = f.read()
        for name in ["footprint.png", "hist_sink_rate_mps.png", "hist_past_threshold_m.png", "hist_lateral_m.png"]:
            png = os.path.join(self.folder, "report", name)
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)
            self.assertGreater(os.path.getsize(png), 5000, name)
            self.assertIn(f'src="report/{name}"', page)
        for v in variants:
            self.assertIn(f"<h3>{v}</h3>", page)
        for c in CRITERIA:
            self.assertIn(f"<td>{c[0]}</td>", page)
        for d in DISPERSIONS:
            self.assertIn(f"<td>{d}</td>", page)
        return page

    def test_three_variants_one_all_diverged(self):
        variants = ["aoa_flare", "pitch_flare", "broken_flare"]
        make_campaign(self.folder, variants, 20, diverged={"broken_flare"})
        page = self.expect_report(variants)
        self.assertIn("<td>broken_flare</td><td>20</td><td>0</td><td>0</td><td>20</td>", page)  # the counts
        self.assertIn("state not finite at t = 41.2 s (20)", page)
        self.assertIn("no estimate", page)
        self.assertIn("<td>does not meet</td>", page)
        self.assertIn("<td>meets</td>", page)

    def test_a_renamed_column_is_found_and_labelled_by_the_schema(self):
        make_campaign(self.folder, ["aoa_flare", "pitch_flare"], 12)
        rename_column(self.folder, "sink_rate_mps", "v_sink")
        done = run_report(self.folder)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.folder, "report.html"), encoding="utf-8") as f:
            page = f.read()
        self.assertIn('src="report/hist_v_sink.png"', page)
        self.assertIn("<h3>Sink rate at touchdown, m/s</h3>", page)  # the schema's label and unit, not the name
        self.assertIn("<td>sink</td><td>v_sink</td>", page)  # the limit judging it, under its new name
        self.assertFalse(os.path.exists(os.path.join(self.folder, "report", "hist_sink_rate_mps.png")))

    def test_a_database_without_the_schema_is_refused_naming_it(self):
        make_campaign(self.folder, ["only"], 3)
        db = sqlite3.connect(os.path.join(self.folder, "campaign.db"))
        db.execute("DROP TABLE columns")
        db.commit()
        db.close()
        done = run_report(self.folder)
        self.assertEqual(done.returncode, 2)
        self.assertIn("campaign.db: no table 'columns'", done.stderr)

    def test_a_single_run(self):
        make_campaign(self.folder, ["only"], 1)
        self.expect_report(["only"])

    def test_a_folder_without_a_database_is_refused(self):
        missing = os.path.join(self.folder, "nowhere")
        done = run_report(missing)
        self.assertEqual(done.returncode, 2)
        self.assertEqual(done.stderr.strip(), f"campaign_report: {missing}: no such folder")
        done = run_report(self.folder)
        self.assertEqual(done.returncode, 2)
        self.assertIn(f"{self.folder}/campaign.db: no such file", done.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.folder, "campaign.db")))  # not created by the reader

    def test_a_database_without_the_tables_is_refused(self):
        sqlite3.connect(os.path.join(self.folder, "campaign.db")).execute("CREATE TABLE runs (run INTEGER)")
        done = run_report(self.folder)
        self.assertEqual(done.returncode, 2)
        self.assertIn("campaign.db: no table 'summary'", done.stderr)
        with open(os.path.join(self.folder, "campaign.db"), "w") as f:
            f.write("not a database, only text that is long enough to be read as one\n" * 20)
        done = run_report(self.folder)
        self.assertEqual(done.returncode, 2)
        self.assertIn("campaign.db: file is not a database", done.stderr)


if __name__ == "__main__":
    unittest.main()

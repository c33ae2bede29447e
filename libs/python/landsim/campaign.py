"""A campaign folder read back (issue 16, docs/python.md "Campaigns"; docs/campaigns.md "Results"): the tables of
DIR/campaign.db as pandas DataFrames, the values as SQLite stores them."""
import os
import sqlite3
from dataclasses import dataclass

import pandas as pd

# The runs table's units, by its columns' suffixes (docs/campaigns.md); a dispersion's column has its campaign file's
# unit, which the table does not say (None).
SUFFIX_UNITS = {"_mps": "m/s", "_deg": "deg", "_m": "m", "_s": "s"}


def column_unit(column):
    if column.startswith("pass_") or column in ("run", "seed", "peak_load_factor", "bank_limit_exceedances"):
        return "1"
    if column in ("variant", "status", "reason"):
        return ""
    for suffix, unit in SUFFIX_UNITS.items():
        if column.endswith(suffix):
            return unit
    return None


@dataclass
class Campaign:
    folder: str
    runs: pd.DataFrame  # one row per run and variant
    summary: pd.DataFrame  # per variant and criterion: the estimate against its limit
    limits: pd.DataFrame  # the criteria and their sources
    info: dict  # the campaign table: key -> value

    def run_folder(self, index):
        """The folder of run `index` (its scenario.yaml flies it again: docs/campaigns.md)."""
        return os.path.join(self.folder, "runs", f"{index:04d}")


def load_campaign(folder):
    """The collected campaign in `folder` (`landsim campaign --out`, or `--collect`)."""
    database = os.path.join(folder, "campaign.db")
    if not os.path.exists(database):
        raise FileNotFoundError(f"{folder}: no campaign.db (not a campaign folder, or not collected: landsim campaign --collect)")
    with sqlite3.connect(f"file:{database}?mode=ro", uri=True) as db:
        tables = {name: pd.read_sql(f'select * from "{name}"', db) for name in ("runs", "summary", "limits", "campaign")}
    runs = tables["runs"]
    runs.attrs["units"] = {c: column_unit(c) for c in runs.columns}
    runs.attrs["file"] = database
    info = dict(zip(tables["campaign"]["key"], tables["campaign"]["value"]))
    return Campaign(folder, runs, tables["summary"], tables["limits"], info)

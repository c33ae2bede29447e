"""A campaign folder read back (issue 16, docs/python.md "Campaigns"; docs/campaigns.md "Results"): the tables of
DIR/campaign.db as pandas DataFrames, the values as SQLite stores them, and the runs table's schema (its `columns`
table: each column's role, quantity, unit and label), by which a reader finds a quantity whatever its column is
called."""
import os
import sqlite3
from dataclasses import dataclass

import pandas as pd

TABLES = ("runs", "summary", "limits", "campaign", "columns")


@dataclass
class Campaign:
    folder: str
    runs: pd.DataFrame  # one row per run and variant
    summary: pd.DataFrame  # per variant and criterion: the estimate against its limit
    limits: pd.DataFrame  # the criteria and their sources
    info: dict  # the campaign table: key -> value
    columns: pd.DataFrame  # the runs table's schema: name, role, quantity, unit, label, a row a column in its order

    def run_folder(self, index):
        """The folder of run `index` (its scenario.yaml flies it again: docs/campaigns.md)."""
        return os.path.join(self.folder, "runs", f"{index:04d}")

    def column(self, quantity):
        """The schema's row of the runs column that holds `quantity` ("touchdown.sink_rate"), as a dict."""
        found = self.columns[self.columns["quantity"] == quantity]
        if found.empty:
            raise KeyError(f"{self.runs.attrs['file']}: no column of the runs table holds '{quantity}'")
        return found.iloc[0].to_dict()

    def of_role(self, role):
        """The names of the runs columns of a role (key, dispersion, figure, criterion), in the table's order."""
        return list(self.columns[self.columns["role"] == role]["name"])


def load_campaign(folder):
    """The collected campaign in `folder` (`landsim campaign --out`, or `--collect`). FileNotFoundError without
    campaign.db; KeyError naming the table a database lacks (one collected by a landsim before the schema: collect it
    again)."""
    database = os.path.join(folder, "campaign.db")
    if not os.path.exists(database):
        raise FileNotFoundError(f"{folder}: no campaign.db (not a campaign folder, or not collected: landsim campaign --collect)")
    with sqlite3.connect(f"file:{database}?mode=ro", uri=True) as db:
        present = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        for name in TABLES:
            if name not in present:
                raise KeyError(f"{database}: no table '{name}'")
        tables = {name: pd.read_sql(f'select * from "{name}" order by rowid', db) for name in TABLES}
    runs, columns = tables["runs"], tables["columns"]
    runs.attrs["units"] = dict(zip(columns["name"], columns["unit"]))
    runs.attrs["file"] = database
    info = dict(zip(tables["campaign"]["key"], tables["campaign"]["value"]))
    return Campaign(folder, runs, tables["summary"], tables["limits"], info, columns)

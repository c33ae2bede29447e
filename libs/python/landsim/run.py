"""A run folder read back (docs/python.md): every vehicle's frames and the recorder's topic files as pandas
DataFrames, the numbers exactly as written (the writers print the shortest digits that give the double back, and
these are parsed with round-trip precision), each frame's units in DataFrame.attrs["units"]."""
import json
import os
from dataclasses import dataclass, field

import pandas as pd

from . import units


@dataclass
class Vehicle:
    id: int
    name: str
    frames: pd.DataFrame  # vehicle_N.csv: one row a frame


@dataclass
class Run:
    folder: str
    manifest: dict
    summary: dict | None  # None: the run did not finish (summary.json is written last)
    vehicles: dict = field(default_factory=dict)  # id -> Vehicle
    topics: dict = field(default_factory=dict)  # the recorder's files of a distributed run: name -> DataFrame

    def recording(self):
        """recording.db's topics decoded (landsim.recording.load_recording): {topic name: DataFrame}."""
        from .recording import load_recording
        return load_recording(self.folder)

    def vehicle(self, name_or_id):
        for v in self.vehicles.values():
            if name_or_id in (v.id, v.name):
                return v
        raise KeyError(f"{self.folder}: no vehicle {name_or_id!r} (there are {[v.name for v in self.vehicles.values()]})")


def read_csv(path, column_units):
    """A CSV of the run folder with its units; a column the table does not know is refused (naming the file)."""
    frame = pd.read_csv(path, float_precision="round_trip", keep_default_na=False, na_values=["nan", "-nan"])
    unknown = [c for c in frame.columns if c not in column_units]
    if unknown:
        raise ValueError(f"{path}: columns {unknown} have no unit in landsim.units")
    frame.attrs["units"] = {c: column_units[c] for c in frame.columns}
    frame.attrs["file"] = path
    return frame


def _json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def load_run(folder):
    """The run in `folder` (a `landsim run --out` folder)."""
    manifest_file = os.path.join(folder, "manifest.json")
    if not os.path.exists(manifest_file):
        raise FileNotFoundError(f"{folder}: no manifest.json (not a run folder, or a run older than issue 16)")
    manifest = _json(manifest_file)
    summary_file = os.path.join(folder, "summary.json")
    run = Run(folder, manifest, _json(summary_file) if os.path.exists(summary_file) else None)
    for v in manifest["vehicles"]:
        path = os.path.join(folder, f"vehicle_{v['id']}.csv")
        if os.path.exists(path):
            run.vehicles[v["id"]] = Vehicle(v["id"], v["name"], read_csv(path, units.FRAME))
    for name, column_units in units.TOPICS.items():
        path = os.path.join(folder, f"{name}.csv")
        if os.path.exists(path):
            run.topics[name] = read_csv(path, column_units)
    return run

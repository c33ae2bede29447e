"""landsim's run folders in Python (issue 16, docs/python.md): pure Python on Debian's numpy, pandas and matplotlib."""
from .run import Run, Vehicle, load_run, read_csv
from .campaign import Campaign, load_campaign
from .plot import plot_approach
from .recording import load_recording
from .report import write_report
from . import units

__all__ = ["Run", "Vehicle", "load_run", "read_csv", "Campaign", "load_campaign", "plot_approach", "write_report", "load_recording", "units"]

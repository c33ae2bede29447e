"""`python3 -m landsim report RUN_DIR`: the run's report.html (report.py); prints its path."""
import sys

from .report import write_report

if len(sys.argv) != 3 or sys.argv[1] != "report":
    sys.exit("usage: python3 -m landsim report RUN_DIR")
try:
    print(write_report(sys.argv[2]))
except (OSError, ValueError, KeyError) as e:
    sys.exit(f"landsim report: {e}")

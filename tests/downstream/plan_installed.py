"""A Python session against the installed phplan (PYTHONPATH = the install's package folder):
plans and verifies the embedded sample scenario. Usage: python3 plan_installed.py PREFIX"""
import sys
from pathlib import Path

import phplan

prefix = Path(sys.argv[1]).resolve()
assert prefix in Path(phplan.__file__).resolve().parents, f"phplan imported from {phplan.__file__}, not {prefix}"
scenario = phplan.default_scenario()
report = phplan.plan(scenario)
verdict = phplan.verify(scenario, report)
print(f"phplan {phplan.__version__} from {phplan.__file__}: {report['status']}, verify {verdict['ok']}")
assert report["status"] == "solved" and verdict["ok"], verdict["failures"]

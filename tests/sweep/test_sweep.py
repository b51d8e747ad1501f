"""`phplan sweep` end to end: the summary against each scenario's report.json, resuming, --jobs,
the progress bar, and the GNU parallel and Slurm scripts joined by `phplan sweep --merge`.

Environment: PHPLAN_BIN (the phplan binary), PHPLAN_SOURCE_DIR (the source tree).
"""

import csv
import json
import os
import pty
import shutil
import subprocess
import time
from pathlib import Path

import pytest

PHPLAN = os.environ["PHPLAN_BIN"]
SOURCE = Path(os.environ["PHPLAN_SOURCE_DIR"])
# Solved (one and two UAVs), infeasible (a goal boxed in by zones) and bad input (a typo).
SCENARIOS = {
    "gentle": SOURCE / "tests/planner/data/gentle-scenario.json",
    "one-uav": SOURCE / "tests/e2e/data/one-uav.json",
    "sample": SOURCE / "tests/planner/data/two-uav-sample.json",
    "boxed": SOURCE / "tests/planner/data/boxed-scenario.json",
    "typo": SOURCE / "tests/planner/data/typo-scenario.json",
}
COLUMNS = ["scenario", "status", "common_length", "arrival_time", "max_length_over_dubins", "seconds", "certificate_nodes", "message"]


def phplan(*args, **kwargs):
    return subprocess.run([PHPLAN, *map(str, args)], capture_output=True, text=True, **kwargs)


def summary(out):
    with open(out / "summary.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert rows and list(rows[0].keys()) == COLUMNS
    return rows


def results(rows):
    """The rows without the wall times, which differ from run to run."""
    return [{k: v for k, v in r.items() if k != "seconds"} for r in rows]


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("scenarios")
    for stem, path in SCENARIOS.items():
        shutil.copy(path, d / f"{stem}.json")
    return d


@pytest.fixture(scope="module")
def sweep(folder, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "out"
    run = phplan("sweep", folder, "--output", out, "--jobs", 1)
    return out, run


def test_summary_rows_match_reports(folder, sweep):
    out, run = sweep
    assert run.returncode == 2, run.stderr  # a bad-input scenario: planned the rest, exit 2
    rows = summary(out)
    assert [r["scenario"] for r in rows] == sorted(SCENARIOS)
    for row in rows:
        if row["status"] == "bad_input":
            assert row["scenario"] == "typo"
            assert "uavs[0].goal.heading_dg: unknown key" in row["message"]
            assert not (out / "typo").exists()
            continue
        report = json.loads((out / row["scenario"] / "report.json").read_text())
        assert row["status"] == report["status"]
        nodes = sum(u[c]["nodes"] for u in report["uavs"] for c in ("curvature", "clearance"))
        nodes += report["separation"]["nodes"] if "separation" in report else 0
        assert int(row["certificate_nodes"]) == nodes
        assert float(row["seconds"]) > 0
        # The scenario's bytes are kept, so `phplan verify` checks the directory on its own.
        assert (out / row["scenario"] / "scenario.json").read_bytes() == SCENARIOS[row["scenario"]].read_bytes()
        if report["status"] == "solved":
            assert float(row["common_length"]) == report["common_length"]
            assert (float(row["arrival_time"]) if row["arrival_time"] else None) == report.get("arrival_time")
            assert float(row["max_length_over_dubins"]) == max(u["length_over_dubins"] for u in report["uavs"])
            verify = phplan("verify", out / row["scenario"] / "scenario.json", out / row["scenario"] / "report.json")
            assert verify.returncode == 0, verify.stdout
        else:
            assert row["common_length"] == "" and row["message"] == report["reason"]
    assert {r["scenario"]: r["status"] for r in rows} == {
        "gentle": "solved", "one-uav": "solved", "sample": "solved", "boxed": "infeasible", "typo": "bad_input"}


def test_rerun_resumes_and_gives_the_same_summary(folder, sweep):
    out, _ = sweep
    before = (out / "summary.csv").read_bytes()
    report_times = {p: p.stat().st_mtime_ns for p in out.glob("*/report.json")}
    start = time.monotonic()
    run = phplan("sweep", folder, "--output", out, "--jobs", 1)
    elapsed = time.monotonic() - start
    assert run.returncode == 2
    assert "; 4 resumed" in run.stderr  # the bad-input scenario is retried
    assert {p: p.stat().st_mtime_ns for p in out.glob("*/report.json")} == report_times
    assert (out / "summary.csv").read_bytes() == before  # times come back from timing.json
    assert elapsed < 1.0


def test_edited_scenario_is_planned_again(folder, sweep, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(sweep[0], out)
    edited = tmp_path / "scenarios"
    shutil.copytree(folder, edited)
    (edited / "gentle.json").write_text((edited / "gentle.json").read_text() + "\n")
    run = phplan("sweep", edited, "--output", out)
    assert "; 3 resumed" in run.stderr and "gentle: solved\n" in run.stderr
    assert (out / "gentle" / "scenario.json").read_bytes() == (edited / "gentle.json").read_bytes()


def test_figures_only_when_asked(folder, sweep, tmp_path):
    assert not list(sweep[0].glob("*/*.png"))
    run = phplan("sweep", folder, "--output", tmp_path, "--jobs", 2, "--figures")
    assert run.returncode == 2
    for row in summary(tmp_path):
        if row["status"] in ("solved", "infeasible"):
            for name in ("plan.png", "profiles.png"):
                assert (tmp_path / row["scenario"] / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert results(summary(tmp_path)) == results(summary(sweep[0]))


def test_two_jobs_give_the_same_summary(folder, sweep, tmp_path):
    run = phplan("sweep", folder, "--output", tmp_path, "--jobs", 2)
    assert run.returncode == 2
    assert results(summary(tmp_path)) == results(summary(sweep[0]))
    for stem in ("gentle", "one-uav", "sample", "boxed"):
        assert (tmp_path / stem / "report.json").read_bytes() == (sweep[0] / stem / "report.json").read_bytes()


def test_progress_bar_on_a_terminal(folder, tmp_path):
    parent, child = pty.openpty()
    run = subprocess.Popen([PHPLAN, "sweep", str(folder), "--output", str(tmp_path), "--jobs", "2"],
                           stdout=subprocess.DEVNULL, stderr=child)
    os.close(child)
    seen = b""
    while True:
        try:
            chunk = os.read(parent, 4096)
        except OSError:  # Linux: the terminal's other end closed
            break
        if not chunk:
            break
        seen += chunk
    os.close(parent)
    assert run.wait() == 2
    text = seen.decode()
    assert "\r[" in text
    assert "] 5/5 solved 3 infeasible 1 bad 1 error 0 resumed 0" in text


def test_gnu_parallel_then_merge_gives_the_sweep_summary(folder, sweep, tmp_path):
    out = tmp_path / "out"
    run = subprocess.run(["bash", SOURCE / "scripts/sweep_parallel.sh", folder, out, "2"],
                         capture_output=True, text=True, env={**os.environ, "PHPLAN": PHPLAN})
    assert run.returncode == 2, run.stderr  # the merge's: a bad-input scenario
    assert results(summary(out)) == results(summary(sweep[0]))
    assert all(r["seconds"] for r in summary(out) if r["status"] != "bad_input")  # --timing


def test_slurm_tasks_then_merge_give_the_sweep_summary(folder, sweep, tmp_path):
    """The array job's tasks run as plain processes (no Slurm here), one per scenario index."""
    out = tmp_path / "out"
    stems = sorted(SCENARIOS)

    def task(i):
        return subprocess.run(["bash", SOURCE / "scripts/sweep_slurm.sh", folder, out], capture_output=True,
                              text=True, env={**os.environ, "PHPLAN": PHPLAN, "SLURM_ARRAY_TASK_ID": str(i)})

    codes = {stems[i]: task(i).returncode for i in range(len(stems)) if stems[i] != "sample"}
    assert codes == {"gentle": 0, "one-uav": 0, "boxed": 0, "typo": 1}  # only bad input fails a task
    # Merged before the last task ran: its row says so.
    merge = phplan("sweep", "--merge", out, folder)
    assert merge.returncode == 2  # bad input outranks a missing plan
    assert {r["scenario"]: r["status"] for r in summary(out)}["sample"] == "missing"
    assert task(stems.index("sample")).returncode == 0
    assert phplan("sweep", "--merge", out, folder).returncode == 2
    assert results(summary(out)) == results(summary(sweep[0]))
    # Without the scenario folder the merge lists the plans it finds.
    assert phplan("sweep", "--merge", out).returncode == 0
    assert results(summary(out)) == [r for r in results(summary(sweep[0])) if r["status"] != "bad_input"]


def test_unwritable_outputs_are_an_error_row_and_the_sweep_goes_on(tmp_path):
    folder = tmp_path / "scenarios"
    folder.mkdir()
    for stem in ("gentle", "boxed"):
        shutil.copy(SCENARIOS[stem], folder / f"{stem}.json")
    out = tmp_path / "out"
    out.mkdir()
    (out / "gentle").write_text("a file where the output directory should be")
    run = phplan("sweep", folder, "--output", out)
    assert run.returncode == 3
    rows = {r["scenario"]: r for r in summary(out)}
    assert rows["gentle"]["status"] == "error" and "gentle" in rows["gentle"]["message"]
    assert rows["boxed"]["status"] == "infeasible"


@pytest.mark.parametrize("args, field", [
    (["no-such-folder", "--output", "{out}"], "no-such-folder: not a folder"),
    (["{empty}", "--output", "{out}"], "no *.json scenario files"),
    (["{folder}"], "--output: required"),
    (["{folder}", "--output", "{out}", "--dt", "0"], "--dt: expected a finite number > 0"),
    (["{folder}", "--output", "{out}", "--jobs", "0"], "--jobs"),
    (["--merge", "{folder}", "--output", "{out}"], "--output: not with --merge"),
])
def test_bad_command_writes_nothing(folder, tmp_path, args, field):
    (tmp_path / "empty").mkdir()
    values = {"out": tmp_path / "out", "empty": tmp_path / "empty", "folder": folder}
    run = phplan("sweep", *(a.format(**values) for a in args))
    assert run.returncode == 2 and field in run.stderr
    assert not (tmp_path / "out").exists()

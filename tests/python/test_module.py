"""The Python module `phplan` against independent references: exact rational arithmetic
(fractions.Fraction) for lengths and end points, numpy for curvature, and the `phplan` command
line for plans, errors, trajectories and certificates.

Environment: PYTHONPATH (the module), PHPLAN_BIN (the phplan binary), PHPLAN_SOURCE_DIR.
"""

import copy
import csv
import json
import math
import os
import subprocess
import threading
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import phplan

PHPLAN = os.environ["PHPLAN_BIN"]
DATA = Path(os.environ["PHPLAN_SOURCE_DIR"]) / "tests/planner/data"
SAMPLE = DATA / "two-uav-sample.json"
GENTLE = DATA / "gentle-scenario.json"


# The sample in paper mode: single quintics, which the per-curve tests below take one by one
# (an optimal plan may fly chains: phplan.segments).
@pytest.fixture(scope="module")
def sample_report():
    return phplan.plan(SAMPLE, mode="paper")


@pytest.fixture(scope="module")
def cli_gentle(tmp_path_factory):
    """`phplan plan` of the gentle scenario: its output directory."""
    out = tmp_path_factory.mktemp("cli") / "gentle"
    subprocess.run([PHPLAN, "plan", GENTLE, "--output", out, "--quiet"], check=True, capture_output=True)
    return out


# Exact polynomials in t with Fraction (or complex-of-Fraction pairs) coefficients, power basis.
def poly_mul(a, b):
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def integral_0_1(p):
    return sum(c / (k + 1) for k, c in enumerate(p))


def exact_preimage(curve):
    """w(t) = w0 (1-t)^2 + 2 w1 (1-t) t + w2 t^2 as (re, im) polynomials in the power basis."""
    parts = []
    for part in ("real", "imag"):
        w0, w1, w2 = (Fraction(getattr(w, part)) for w in curve.preimage)
        parts.append([w0, 2 * (w1 - w0), w0 - 2 * w1 + w2])
    return parts


def exact_length(curve):
    u, v = exact_preimage(curve)
    sigma = [a + b for a, b in zip(poly_mul(u, u), poly_mul(v, v))]  # |w|^2
    return integral_0_1(sigma)


def exact_displacement(curve):
    u, v = exact_preimage(curve)
    x = [a - b for a, b in zip(poly_mul(u, u), poly_mul(v, v))]  # Re w^2
    y = [2 * c for c in poly_mul(u, v)]                          # Im w^2
    return integral_0_1(x), integral_0_1(y)


def test_plan_solves_the_sample_with_equal_lengths(sample_report):
    assert sample_report["status"] == "solved" and sample_report["mode"] == "paper"
    common = sample_report["common_length"]
    for uav in sample_report["uavs"]:
        assert abs(uav["length"] - common) <= 1e-9 * common
        # The curve the report names has that length, exactly (up to the final rounding).
        assert abs(float(exact_length(phplan.curves(sample_report)[uav["id"]])) - common) <= 1e-9 * common


def test_plan_equals_the_cli_report(cli_gentle):
    cli_report = json.loads((cli_gentle / "report.json").read_text())
    assert phplan.plan(GENTLE) == cli_report
    assert phplan.plan(json.loads(GENTLE.read_text())) == cli_report  # a dict plans the same
    assert phplan.plan(str(GENTLE), mode="paper")["mode"] == "paper"


def test_verify_holds_and_a_tampered_report_fails(sample_report):
    assert phplan.verify(SAMPLE, sample_report)["ok"]
    tampered = copy.deepcopy(sample_report)
    tampered["uavs"][0]["preimage"]["w1"][0] += 1e-6
    verdict = phplan.verify(SAMPLE, tampered)
    assert not verdict["ok"] and verdict["failures"]


def test_input_error_is_the_cli_message(tmp_path):
    typo = DATA / "typo-scenario.json"
    with pytest.raises(phplan.InputError) as error:
        phplan.plan(typo)
    cli = subprocess.run([PHPLAN, "plan", typo, "--output", tmp_path / "out"], capture_output=True, text=True)
    assert cli.returncode == 2 and cli.stderr == f"phplan: {error.value}\n"
    assert error.value.json_path == "uavs[0].goal.heading_dg"
    assert error.value.file == str(typo)
    assert isinstance(error.value, ValueError)


@pytest.mark.parametrize("mutate, path", [
    (lambda s: s["uavs"][0]["start"].update(x="far"), "uavs[0].start.x"),
    (lambda s: s.update(separation=-1), "separation"),
    (lambda s: s["zones"][1]["circle"].update(radius=0), "zones[1].circle.radius"),
])
def test_input_error_names_the_field_of_a_dict(mutate, path):
    scenario = json.loads(SAMPLE.read_text())
    mutate(scenario)
    with pytest.raises(phplan.InputError, match=path.replace("[", r"\[").replace("]", r"\]")) as error:
        phplan.plan(scenario)
    assert error.value.json_path == path


def test_bad_mode_and_missing_files_are_input_errors(sample_report):
    with pytest.raises(phplan.InputError, match="mode: expected"):
        phplan.plan(GENTLE, mode="best")
    with pytest.raises(phplan.InputError, match="no-such.json"):
        phplan.plan(DATA / "no-such.json")
    with pytest.raises(phplan.InputError, match="no-such-report.json"):
        phplan.verify(SAMPLE, DATA / "no-such-report.json")


def test_length_is_the_exact_integral_of_sigma(sample_report):
    for curve in phplan.curves(sample_report).values():
        assert curve.length == float(exact_length(curve))  # correctly rounded, both


def test_end_point_and_samples(sample_report):
    for curve in phplan.curves(sample_report).values():
        dx, dy = exact_displacement(curve)
        end = complex(float(curve.start.real + dx), float(curve.start.imag + dy))
        assert abs(curve.point(1.0) - end) <= 1e-12 * abs(end)
        assert abs(complex(*curve.control_points[5]) - end) <= 1e-12 * abs(end)
        xy = curve.sample(50)
        assert xy.shape == (50, 2)
        assert complex(*xy[0]) == curve.start and complex(*xy[-1]) == curve.point(1.0)
        assert np.allclose(xy[:, 0] + 1j * xy[:, 1], curve.point(np.linspace(0, 1, 50)), rtol=0, atol=1e-12)


def test_curvature_against_numpy(sample_report):
    t = np.linspace(0, 1, 101)
    for curve in phplan.curves(sample_report).values():
        w0, w1, w2 = curve.preimage
        w = w0 * (1 - t) ** 2 + 2 * w1 * (1 - t) * t + w2 * t ** 2
        dw = 2 * (1 - t) * (w1 - w0) + 2 * t * (w2 - w1)
        kappa = 2 * np.imag(np.conj(w) * dw) / np.abs(w) ** 4
        assert np.allclose(curve.curvature(t), kappa, rtol=1e-12, atol=0)
        assert np.allclose(curve.speed(t), np.abs(w) ** 2, rtol=1e-12, atol=0)


def test_trajectory_columns_are_the_cli_csv(cli_gentle):
    report = json.loads((cli_gentle / "report.json").read_text())
    columns = phplan.curves(report)["A"].trajectory(speed=1.0, dt=0.1)
    with open(cli_gentle / "A.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(columns) == list(rows[0])
    for name, values in columns.items():
        assert values.shape == (len(rows),)
        assert values.tolist() == [float(r[name]) for r in rows]


def test_certificates_agree_with_cli_verify(sample_report, tmp_path):
    (tmp_path / "report.json").write_text(json.dumps(sample_report))
    cli = subprocess.run([PHPLAN, "verify", SAMPLE, tmp_path / "report.json", "--json"], capture_output=True,
                         text=True, check=True)
    verified = {u["id"]: u for u in json.loads(cli.stdout)["uavs"]}
    scenario = json.loads(SAMPLE.read_text())
    rho, d_s = scenario["defaults"]["min_turn_radius"], scenario["defaults"]["safety_margin"]
    curves = phplan.curves(sample_report)
    for uav_id, curve in curves.items():
        kappa = phplan.certify_curvature(curve, 1 / rho)
        clear = phplan.certify_clearance(curve, phplan.scenario(SAMPLE), d_s)
        assert kappa.certified and kappa.lower <= kappa.upper and kappa.witness_t is None
        assert clear.certified and clear.lower <= clear.upper and clear.witness_t is None
        assert (kappa.lower, kappa.upper) == (verified[uav_id]["curvature"]["lower"], verified[uav_id]["curvature"]["upper"])
        assert (clear.lower, clear.upper) == (verified[uav_id]["clearance"]["lower"], verified[uav_id]["clearance"]["upper"])
        # Zones given as the scenario's dicts decide the same.
        same = phplan.certify_clearance(curve, scenario["zones"], d_s)
        assert (same.lower, same.upper) == (clear.lower, clear.upper)
    separation = phplan.certify_separation(curves["UAV1"], curves["UAV2"], scenario["separation"])
    cli_separation = json.loads(cli.stdout)["separation"][0]
    assert separation.certified and (separation.lower, separation.upper) == (cli_separation["lower"], cli_separation["upper"])


def test_refuted_certificates_carry_witnesses(sample_report):
    curve = phplan.curves(sample_report)["UAV1"]
    kappa = phplan.certify_curvature(curve, 0.01)  # far below the path's curvature
    assert not kappa.certified and kappa.lower > 0.01
    assert abs(curve.curvature(kappa.witness_t)) > 0.01
    zone = [{"id": "on-path", "circle": {"center": list(curve.sample(3)[1]), "radius": 1.0}}]
    clear = phplan.certify_clearance(curve, zone, 0.0)
    assert not clear.certified and clear.upper < 0 and clear.witness_t is not None
    with pytest.raises(phplan.InputError, match=r"zones\[0\]\.circle\.radius"):
        phplan.certify_clearance(curve, [{"id": "z", "circle": {"center": [0, 0], "radius": -1}}], 0.0)
    # One path flown twice, at speeds 1 and 2: together at the start, then apart.
    sep = phplan.certify_separation(curve, curve, 0.5, speed_a=1.0, speed_b=2.0)
    assert not sep.certified and 0 <= sep.lower <= sep.upper <= 1e-9 and sep.witness_time is not None
    assert sep.witness_s == sep.witness_time  # a's arc length at speed 1
    with pytest.raises(ValueError):
        phplan.certify_separation(curve, curve, 0.5, speed_a=0.0)


def test_hermite_gives_four_branches_reaching_the_goal():
    p0, p5, d0, d5 = 0j, 30 + 24j, 38.4j, 38.4 + 0j
    branches = phplan.hermite(p0, p5, d0, d5)
    assert len(branches.curves) == 4 and len(branches.bending_energy) == 4
    assert branches.bending_energy[branches.chosen] == min(branches.bending_energy)
    for curve in branches.curves:
        assert curve.start == p0
        assert abs(curve.point(1.0) - p5) <= 1e-12 * abs(p5)
        w0, _, w2 = curve.preimage
        assert abs(w0 ** 2 - d0) <= 1e-12 * abs(d0) and abs(w2 ** 2 - d5) <= 1e-12 * abs(d5)  # r' = w^2
    posed = phplan.hermite_from_poses((0, 0, 90), (30, 24, 0), 38.4, 38.4)
    for a, b in zip(posed.curves, branches.curves):
        assert abs(a.point(1.0) - b.point(1.0)) <= 1e-12 * abs(p5)
    with pytest.raises(ValueError):
        phplan.hermite(1 + 1j, 1 + 1j, 1, 1)


def test_planning_releases_the_gil():
    """While one thread plans, another keeps running Python code."""
    done = threading.Event()
    ticks = 0

    def plan():
        phplan.plan(SAMPLE)
        done.set()

    worker = threading.Thread(target=plan)
    worker.start()
    time.sleep(0.05)  # let the plan get into C++
    start = time.monotonic()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert time.monotonic() - start > 0.2 and ticks > 50


def test_default_scenario_and_version():
    scenario = phplan.default_scenario()
    assert phplan.scenario(scenario).uav_ids == ["UAV1", "UAV2"]
    assert phplan.__version__.count(".") == 2


def test_ed269_zones_are_the_cli_output(tmp_path):
    zones_file = DATA / "ed269-zones.json"
    out = tmp_path / "zones.json"
    subprocess.run([PHPLAN, "zones", zones_file, "--origin", "48.85,2.35", "--origin-altitude", "35", "--output", out],
                   check=True, capture_output=True)
    with pytest.warns(UserWarning, match=r"UASZoneList\[2\]\.geometry\[0\]\.horizontalProjection\.coordinates\[0\]\[0\]"):
        converted = phplan.ed269_zones(zones_file, (48.85, 2.35), altitude=35)
    assert converted == json.loads(out.read_text())
    assert [z["id"] for z in converted["zones"]] == ["PRKSQ", "STADE", "CTR1.0", "CTR1.1", "NORTH"]
    # A dict works too; its errors name the JSON path, an origin out of range is a ValueError.
    document = json.loads(zones_file.read_text())
    with pytest.warns(UserWarning):
        assert phplan.ed269_zones(document, (48.85, 2.35), 35) == converted
    document["UASZoneList"][1]["geometry"][0]["horizontalProjection"]["radius"] = -1
    with pytest.raises(phplan.InputError) as error:
        phplan.ed269_zones(document, (48.85, 2.35))
    assert error.value.json_path == "UASZoneList[1].geometry[0].horizontalProjection.radius"
    with pytest.raises(ValueError, match="latitude"):
        phplan.ed269_zones(zones_file, (91, 2.35))


def test_arrival_schedule_fields_and_verify():
    """A schedule (one UAV at speed 2, arriving 3 s after T): the report's length is speed x
    arrival_time, checked here in exact rationals from the curve's preimage."""
    doc = json.loads(GENTLE.read_text())
    doc["uavs"][0]["speed"] = 2.0
    doc["uavs"][0]["arrival_offset"] = 3.0
    s = phplan.scenario(doc)
    assert s.has_arrival_schedule and s.speeds == [2.0] and s.arrival_offsets == [3.0]
    report = phplan.plan(doc)
    assert report["status"] == "solved" and "common_length" in report  # one UAV: lengths are equal
    uav = report["uavs"][0]
    assert uav["speed"] == 2.0 and uav["arrival_time"] == report["arrival_time"] + 3.0
    exact = exact_length(phplan.curves(report)[uav["id"]])
    target = Fraction(uav["speed"]) * Fraction(uav["arrival_time"])
    assert abs(exact - target) <= Fraction(1e-12) * target
    assert phplan.verify(doc, report)["ok"]


def test_verify_judges_an_unsafe_start(tmp_path):
    """A start within the safety margin of a zone: planning refuses it, verify judges it."""
    scenario = DATA / "near-zone-scenario.json"
    with pytest.raises(phplan.InputError, match=r"uavs\[1\]\.start"):
        phplan.plan(scenario)
    verdict = phplan.verify(scenario, DATA / "near-zone-report-foreign.json")
    assert not verdict["ok"]
    assert [u["clearance"]["certified"] for u in verdict["uavs"]] == [True, False]


# Spatial curves (report.md, "Spatial paths"), against exact rationals and numpy.

def spatial_hodograph(preimage):
    """The Bernstein coefficients (degree 4) of r' = A i A*, exactly, from report.md's formulas."""
    a = [[Fraction(v) for v in q] for q in preimage]

    def form(p, q):  # the polarised components of A i A*
        return (p[0] * q[0] + p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
                p[0] * q[3] + p[3] * q[0] + p[1] * q[2] + p[2] * q[1],
                p[1] * q[3] + p[3] * q[1] - p[0] * q[2] - p[2] * q[0])
    pairs = [form(a[0], a[0]), form(a[0], a[1]), None, form(a[1], a[2]), form(a[2], a[2])]
    f02, f11 = form(a[0], a[2]), form(a[1], a[1])
    pairs[2] = tuple((f02[c] + 2 * f11[c]) / 3 for c in range(3))
    return pairs


@pytest.fixture(scope="module")
def climbing_curve():
    planar = phplan.hermite_from_poses((0, 0, 0), (20, 5, 0), 20, 20).curves[0]
    return planar, phplan.SpatialPHQuintic.lifted(planar, 10.0, 5.0)


def test_spatial_curve_control_points_and_length_are_exact(climbing_curve):
    _, c = climbing_curve
    h = spatial_hodograph(c.preimage)
    p = [tuple(Fraction(v) for v in c.start)]
    for k in range(5):
        p.append(tuple(p[-1][i] + h[k][i] / 5 for i in range(3)))
    assert np.allclose(c.control_points, np.array([[float(v) for v in q] for q in p]), rtol=0, atol=1e-12)
    a = [[Fraction(v) for v in q] for q in c.preimage]
    dot = lambda p_, q_: sum(x * y for x, y in zip(p_, q_))
    sigma = [dot(a[0], a[0]), dot(a[0], a[1]), (dot(a[0], a[2]) + 2 * dot(a[1], a[1])) / 3, dot(a[1], a[2]), dot(a[2], a[2])]
    assert c.length == float(sum(sigma) / 5)  # the exact integral of sigma, rounded once
    xyz = c.sample(50)
    assert xyz.shape == (50, 3)
    assert np.allclose(xyz[-1], [float(v) for v in p[5]], atol=1e-12)
    assert np.allclose(c.point(np.array([0.0, 1.0])), [[float(v) for v in p[0]], [float(v) for v in p[5]]], atol=1e-12)
    assert c.point(0.5).shape == (3,)


def test_spatial_curve_tangent_curvature_and_climb_against_numpy(climbing_curve):
    planar, c = climbing_curve
    h = np.array([[float(v) for v in q] for q in spatial_hodograph(c.preimage)])  # (5, 3) Bernstein of r'
    t = np.linspace(0, 1, 41)
    basis = np.array([[math_comb(4, k) * (1 - s) ** (4 - k) * s ** k for k in range(5)] for s in t])
    dbasis = np.array([[4 * ((math_comb(3, k - 1) * (1 - s) ** (4 - k) * s ** (k - 1) if k > 0 else 0)
                             - (math_comb(3, k) * (1 - s) ** (3 - k) * s ** k if k < 4 else 0)) for k in range(5)] for s in t])
    d1, d2 = basis @ h, dbasis @ h
    speed = np.linalg.norm(d1, axis=1)
    assert np.allclose(c.tangent(t), d1 / speed[:, None], atol=1e-12)
    assert np.allclose(c.curvature(t), np.linalg.norm(np.cross(d1, d2), axis=1) / speed ** 3, rtol=1e-9, atol=1e-12)
    assert np.allclose(c.climb(t), np.degrees(np.arcsin(d1[:, 2] / speed)), atol=1e-9)
    # The lift: a constant 5 degrees, curvature the planar one times cos^2(5 deg).
    assert np.allclose(c.climb(t), 5.0, atol=1e-9)
    assert np.allclose(c.curvature(t), np.abs(planar.curvature(t)) * np.cos(np.radians(5)) ** 2, rtol=1e-9, atol=1e-12)
    climb = phplan.certify_climb(c, 12, 4)
    assert not climb.certified and climb.witness_t is not None and c.climb(climb.witness_t) > 4
    assert phplan.certify_climb(c, 12, 6).certified
    assert phplan.certify_spatial_curvature(c, 1 / 3).certified
    columns = c.trajectory(speed=2.0, dt=0.5)
    assert list(columns) == ["time", "s", "x", "y", "z", "heading_deg", "climb_deg", "curvature"]
    assert np.allclose(columns["climb_deg"], 5.0, atol=1e-9)
    assert columns["s"][-1] == c.length


def math_comb(n, k):
    return math.comb(n, k)


def test_spatial_reports_verify_and_give_spatial_segments():
    report = json.loads((DATA / "spatial-climb-report-foreign.json").read_text())
    verdict = phplan.verify(DATA / "spatial-climb-scenario.json", report)
    assert verdict["ok"], verdict["failures"]
    assert verdict["uavs"][0]["climb"]["certified"]
    curve = phplan.curves(report)["A"]
    assert isinstance(curve, phplan.SpatialPHQuintic)
    assert np.allclose(curve.point(1.0), [15.9375, 0, 12], atol=0)
    low = phplan.verify(DATA / "spatial-low-zone-scenario.json", report)
    assert not low["ok"] and "zone LOW" in low["failures"][0]

"""phplan from Python: certified PH-quintic path planning for UAV fleets.

    import phplan
    report = phplan.plan("scenario.json")          # or a dict; mode="paper" for the seed paper's stages
    assert phplan.verify("scenario.json", report)["ok"]
    curve = phplan.curves(report)["UAV1"]          # the exact path: a PHQuintic
    xy = curve.sample(200)                         # (200, 2) numpy array

Scenarios and reports are given as dicts (the JSON documents of ../shared/spec), paths, or
`Scenario` objects, and are read by the same readers as the `phplan` command line: bad input
raises `InputError` with the CLI's message, naming the JSON path. Planning, verification and
the certificates release the GIL. README.md ("Use phplan from Python") and docs/library.md.
"""

import json
import os
import warnings
from collections.abc import Mapping

from ._phplan import (
    ClearanceCertificate,
    CurvatureCertificate,
    HermiteBranches,
    ClimbCertificate,
    InputError,
    PHQuintic,
    Scenario,
    SeparationCertificate,
    SpatialPHQuintic,
    Zones,
    __version__,
    certify_climb,
    certify_curvature,
    certify_separation,
    certify_spatial_curvature,
    hermite,
    hermite_from_poses,
)
from . import _phplan

__all__ = [
    "ClearanceCertificate", "ClimbCertificate", "CurvatureCertificate", "HermiteBranches", "InputError", "PHQuintic",
    "Scenario", "SeparationCertificate", "SpatialPHQuintic", "Zones", "certify_clearance", "certify_climb",
    "certify_curvature", "certify_separation", "certify_spatial_curvature", "curves", "default_scenario", "ed269_zones", "hermite", "hermite_from_poses", "plan",
    "scenario", "segments", "verify",
]


def scenario(source, accept_unsafe_ends=False):
    """A validated Scenario from a dict, a path (str or os.PathLike) or a Scenario. With
    accept_unsafe_ends, a start or goal within its safety margin of a zone is kept (for verify,
    which judges it) rather than raised as InputError."""
    if isinstance(source, Scenario):
        return source
    if isinstance(source, Mapping):
        return Scenario.from_json(json.dumps(source), "(scenario dict)", accept_unsafe_ends)
    return Scenario.load(os.fspath(source), accept_unsafe_ends)


def default_scenario():
    """The embedded sample scenario (what `phplan plan` plans with no scenario), as a dict."""
    return json.loads(_phplan.default_scenario_json())


def plan(scenario_source, mode="optimal"):
    """Plans a scenario (dict, path or Scenario); returns the report (report.json) as a dict."""
    return _phplan.plan_json(scenario(scenario_source), mode)


def verify(scenario_source, report):
    """Re-checks every claim of a report (dict or path) against a scenario, from the curves'
    start and preimage alone; returns `phplan verify --json`'s object, whose "ok" is the verdict."""
    if isinstance(report, Mapping):
        text, source = json.dumps(report), "(report dict)"
    else:
        source = os.fspath(report)
        text = _phplan.read_text_file(source)
    return _phplan.verify_json(scenario(scenario_source, accept_unsafe_ends=True), text, source)


def ed269_zones(source, origin, altitude=0.0):
    """EUROCAE ED-269 UAS zones (a dict or a path) as scenario zones, `phplan zones`' output
    {"zones": [...]}: origin = (latitude, longitude) of the local frame in WGS 84 degrees,
    altitude = the ground's there in metres above mean sea level (docs/formats.md). The CLI's
    warnings (edges whose GeoJSON reading differs) are issued with warnings.warn."""
    if isinstance(source, Mapping):
        text, name = json.dumps(source), "(ED-269 dict)"
    else:
        name = os.fspath(source)
        text = _phplan.read_text_file(name)
    latitude, longitude = origin
    zones, notes = _phplan.ed269_zones_json(text, name, latitude, longitude, altitude)
    for note in notes:
        warnings.warn(f"{name}: {note}", stacklevel=2)
    return zones


def certify_clearance(curve, zones, required, tolerance=1e-9):
    """Proves or refutes min over t and zones of the signed distance >= required and encloses
    that minimum. zones: a Scenario, a Zones, or a list of zone dicts as in a scenario."""
    if isinstance(zones, Scenario):
        zones = zones.zones
    elif not isinstance(zones, Zones):
        zones = Zones.from_json(json.dumps(list(zones)), "(zones list)")
    return _phplan.certify_clearance(curve, zones, required, tolerance)


def segments(report):
    """The exact path of every UAV of a report (dict): {id: [PHQuintic, ...]}, the segments flown
    in order (one for a single quintic), each from its start + preimage. A spatial path (start
    [x, y, z], preimage A0, A1, A2) gives SpatialPHQuintic segments."""
    def point(xy):
        return complex(xy[0], xy[1])

    def curve(entry):
        if len(entry["start"]) == 3:
            return SpatialPHQuintic(entry["start"], *(entry["preimage"][a] for a in ("A0", "A1", "A2")))
        return PHQuintic(point(entry["start"]), *(point(entry["preimage"][w]) for w in ("w0", "w1", "w2")))
    return {u["id"]: [curve(s) for s in u["segments"]] if "segments" in u else [curve(u)] for u in report["uavs"]}


def curves(report):
    """The exact path of every single-quintic UAV of a report (dict): {id: PHQuintic or
    SpatialPHQuintic}. A UAV
    flying a chain is a ValueError naming it; `segments(report)` gives every path."""
    out = {}
    for uav_id, path in segments(report).items():
        if len(path) != 1:
            raise ValueError(f"uav {uav_id!r} flies {len(path)} segments: use phplan.segments(report)")
        out[uav_id] = path[0]
    return out

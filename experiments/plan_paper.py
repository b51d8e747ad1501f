# %% [markdown]
# # The paper scenario from Python
#
# Plans the embedded `paper` scenario (two UAVs, three zones, rho = 3, d_s = 3.01;
# docs/planner.md) with `phplan.plan`, re-checks the report with `phplan.verify`, and plots the
# certified paths with their safety corridors and the zones, and the curvature along each
# path against the bound 1/rho. Cells are `# %%` blocks (Jupyter, VS Code); as a script:
#
#     PYTHONPATH=build/python python3 experiments/plan_paper.py [OUTPUT_DIR]
#
# writes OUTPUT_DIR/plan_paper.png (default: the current folder).

# %%
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np

import phplan

output_dir = sys.argv[1] if len(sys.argv) > 1 else "."

# %% Plan and verify
scenario = phplan.default_scenario()
report = phplan.plan(scenario, mode="optimal")
verdict = phplan.verify(scenario, report)
print(f"{scenario['name']}: {report['status']}, common length {report.get('common_length')}, "
      f"verify {'ok' if verdict['ok'] else verdict['failures']}")
assert report["status"] == "solved" and verdict["ok"]

# %% The paths, their d_s corridors and the zones
curves = phplan.curves(report)
margin = scenario["defaults"]["safety_margin"]
rho = scenario["defaults"]["min_turn_radius"]
fig, (ax_map, ax_kappa) = plt.subplots(1, 2, figsize=(12, 5))
for zone in scenario["zones"]:
    shape = (plt.Polygon(zone["polygon"]) if "polygon" in zone
             else plt.Circle(zone["circle"]["center"], zone["circle"]["radius"]))
    shape.set(color="tab:red", alpha=0.4)
    ax_map.add_patch(shape)
t = np.linspace(0, 1, 400)
for uav_id, curve in curves.items():
    xy = curve.sample(len(t))
    line, = ax_map.plot(xy[:, 0], xy[:, 1], label=f"{uav_id} (L = {curve.length:.4f})")
    w0, w1, w2 = curve.preimage
    hodograph = (w0 * (1 - t) ** 2 + 2 * w1 * (1 - t) * t + w2 * t ** 2) ** 2  # r'(t) = w(t)^2
    normal = 1j * hodograph / np.abs(hodograph)
    for side in (-1, 1):  # every zone stays outside r +- d_s N (certified clearance >= d_s)
        edge = xy[:, 0] + 1j * xy[:, 1] + side * margin * normal
        ax_map.plot(edge.real, edge.imag, ls="--", lw=0.7, color=line.get_color())
    ax_map.plot(*curve.control_points.T, "o:", ms=3, alpha=0.5, color=line.get_color())
ax_map.set_aspect("equal")
ax_map.set_title("certified paths (dashed: d_s on either side; dotted: control polygons)")
ax_map.legend()

# %% Curvature along arc length, against the bound
for uav_id, curve in curves.items():
    columns = curve.trajectory(speed=1.0, dt=0.05)
    line, = ax_kappa.plot(columns["s"], np.abs(columns["curvature"]), label=uav_id)
    certificate = phplan.certify_curvature(curve, 1 / rho)
    ax_kappa.axhline(certificate.upper, ls=":", lw=0.8, color=line.get_color())
ax_kappa.axhline(1 / rho, color="k", label="1 / rho")
ax_kappa.set_xlabel("arc length s")
ax_kappa.set_ylabel("|curvature|")
ax_kappa.set_title("curvature (dotted: certified maxima)")
ax_kappa.legend()

# %% Save
os.makedirs(output_dir, exist_ok=True)
path = os.path.join(output_dir, "plan_paper.png")
fig.tight_layout()
fig.savefig(path, dpi=100)
print(f"wrote {path}")

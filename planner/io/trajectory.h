// Trajectories (report.md, "Trajectories"): what a flight controller or simulator consumes.
// One row per time step at constant speed along the whole path (a chain of PH quintics flown in
// order), first at time 0 (the start pose), last exactly at the arrival (s = length, the goal
// pose).
#pragma once

#include "ph_quintic.h"
#include "spatial_ph_quintic.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phplan {

// One time step: the columns of the CSV.
struct TrajectoryRow {
  double time, s, x, y, heading_deg, curvature;
};

// The rows at time k dt (s = speed k dt < L), then the arrival row at s = L, t = 1, time
// `arrival` (a scheduled arrival, report.md; default L / speed).
// speed and dt must be finite and > 0 (else std::invalid_argument).
std::vector<TrajectoryRow> trajectory_rows(std::span<const PHQuintic<double>> path, double speed, double dt,
                                           std::optional<double> arrival = std::nullopt);

// CSV with header `time,s,x,y,heading_deg,curvature`; heading in degrees counter-clockwise
// from +x, curvature signed (positive turning left): trajectory_rows in shortest round-trip form.
std::string trajectory_csv(std::span<const PHQuintic<double>> path, double speed, double dt,
                           std::optional<double> arrival = std::nullopt);

// A spatial path's time step (report.md, "Spatial paths"): heading of the horizontal
// projection, climb the flight-path angle (degrees), curvature the unsigned 3D curvature.
struct SpatialTrajectoryRow {
  double time, s, x, y, z, heading_deg, climb_deg, curvature;
};
// As trajectory_rows, along the 3D arc length.
std::vector<SpatialTrajectoryRow> spatial_trajectory_rows(std::span<const SpatialPHQuintic<double>> path, double speed,
                                                          double dt, std::optional<double> arrival = std::nullopt);
// CSV with header `time,s,x,y,z,heading_deg,climb_deg,curvature`.
std::string trajectory_csv(std::span<const SpatialPHQuintic<double>> path, double speed, double dt,
                           std::optional<double> arrival = std::nullopt);

// v in the shortest decimal form that reads back to the same binary64 ("-0" is written "0"):
// how phplan's CSV files write numbers.
std::string shortest_decimal(double v);

}  // namespace phplan

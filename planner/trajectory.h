// Trajectories (report.md, "Trajectories"): what a flight controller or simulator consumes.
// One row per time step at constant speed, first at time 0 (the start pose), last exactly at
// the arrival (s = length, the goal pose).
#pragma once

#include "ph_quintic.h"

#include <string>

namespace phplan {

// CSV with header `time,s,x,y,heading_deg,curvature`; heading in degrees counter-clockwise
// from +x, curvature signed (positive turning left). speed and dt must be finite and > 0.
std::string trajectory_csv(const PHQuintic<double>& curve, double speed, double dt);

}  // namespace phplan

// Trajectories (report.md, "Trajectories"): what a flight controller or simulator consumes.
// One row per time step at constant speed along the whole path (a chain of PH quintics flown in
// order), first at time 0 (the start pose), last exactly at the arrival (s = length, the goal
// pose).
#pragma once

#include "ph_quintic.h"

#include <span>
#include <string>

namespace phplan {

// CSV with header `time,s,x,y,heading_deg,curvature`; heading in degrees counter-clockwise
// from +x, curvature signed (positive turning left). speed and dt must be finite and > 0.
std::string trajectory_csv(std::span<const PHQuintic<double>> path, double speed, double dt);

}  // namespace phplan

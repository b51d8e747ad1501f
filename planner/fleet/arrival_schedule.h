// A fleet's arrival schedule (scenario.md, "arrival"): one common departure; UAV i flies at its
// constant speed v_i and arrives at T + o_i, so its path is v_i (T + o_i) long. The planner
// searches the fleet's arrival time T; with unit speeds and no offsets the length is T itself
// (the equal-length plan, bit for bit).
#pragma once

#include "scenario.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace phplan {

struct ArrivalSchedule {
  std::vector<double> speeds, offsets;  // per UAV, v_i > 0 and o_i >= 0

  // The scenario's schedule as planned: one speed and no offsets is the equal-length plan,
  // planned at unit speed (T is then the common length; the report divides by the speed), so
  // that it is today's plan whatever the speed.
  static ArrivalSchedule of(const Scenario& scenario) {
    ArrivalSchedule s;
    for (const UavSpec& u : scenario.uavs) {
      s.speeds.push_back(u.speed);
      s.offsets.push_back(u.arrival_offset);
    }
    if (s.unit_equivalent()) s.speeds.assign(s.size(), 1.0);
    return s;
  }
  // One speed and no offsets: every length is the same, the speed only scales time.
  bool unit_equivalent() const {
    return equal_lengths() && std::all_of(offsets.begin(), offsets.end(), [](double o) { return o == 0; });
  }

  std::size_t size() const { return speeds.size(); }
  // UAV i's arrival and path length when the fleet arrives at T.
  double arrival(std::size_t i, double fleet_arrival) const { return fleet_arrival + offsets[i]; }
  double length(std::size_t i, double fleet_arrival) const { return speeds[i] * arrival(i, fleet_arrival); }
  std::vector<double> lengths(double fleet_arrival) const {
    std::vector<double> out;
    for (std::size_t i = 0; i < size(); ++i) out.push_back(length(i, fleet_arrival));
    return out;
  }
  // The least T UAV i can meet when its shortest path is `shortest` long (it cannot fly less).
  double least_arrival(std::size_t i, double shortest) const { return shortest / speeds[i] - offsets[i]; }
  // The largest offset: the last UAV arrives at T + latest_offset().
  double latest_offset() const { return offsets.empty() ? 0 : *std::max_element(offsets.begin(), offsets.end()); }
  // Every UAV flies the same length whatever T (one speed, one offset): a common length exists.
  bool equal_lengths() const {
    for (std::size_t i = 1; i < size(); ++i)
      if (speeds[i] != speeds[0] || offsets[i] != offsets[0]) return false;
    return true;
  }
};

}  // namespace phplan

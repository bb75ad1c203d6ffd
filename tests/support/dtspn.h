#pragma once
// The DTSPN oracle of the tests: OptimalDTSPN's published best tours for the instances copied
// into tests/data/dtspn/instances/ (source and licence in tests/data/dtspn/LICENSE), rebuilt as
// plans with sensepath's own Dubins paths.

#include <string>
#include <vector>

#include "sensepath/core/plan_result.h"
#include "sensepath/core/scenario.h"

namespace sensepath::testing {

/// tests/data/dtspn/instances in the source tree.
std::string DtspnDataDir();

struct DtspnTour {
  std::string name;        ///< instance, e.g. "dtspn-06-01-025-1"
  double turn_radius = 0;  ///< reference.csv
  double lower_bound = 0, upper_bound = 0;
  std::vector<Pose> visits;  ///< upper_bound_tours.csv, in tour order
  std::vector<double> legs;  ///< the stated Dubins length from visit k to visit k + 1 (mod n)
};

/// Every tour of upper_bound_tours.csv with its bounds from reference.csv.
std::vector<DtspnTour> ReadDtspnTours();
/// The instance file of `tour` read as a scenario (ParseDtspn at the tour's turn radius).
Scenario DtspnScenario(const DtspnTour& tour);

/// The tour as a plan: from visit 0, the shortest Dubins path to each next visit, the last one
/// closing on visit 0; `length` the sum of the legs. Order and visits are left empty.
PlanResult DtspnTourPlan(const DtspnTour& tour);

}  // namespace sensepath::testing

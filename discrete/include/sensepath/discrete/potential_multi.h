#pragma once
// Multi-source potential field (thesis §3.3.2): every unsensed target pulls with the forcing
// function F = sum_i (1 + cos gamma_i) d_i (d_i the vector to target i, gamma_i its angle off
// the heading), so targets ahead pull harder than targets behind; the vehicle moves to the
// child nearest the point p + F. Degenerate cases of the prose (F = 0: every target straight
// behind, or the vehicle on the bisector of two targets) fall back to the nearest target's pull
// for that step, the "never let the force be zero" remedy the thesis mentions; the §3.1.4
// turn-circle rule is applied with respect to the nearest target. The method has no
// convergence guarantee, so a step cap ends it with status kStepLimit.

#include <vector>

#include "sensepath/core/planner.h"
#include "sensepath/discrete/potential_single.h"

namespace sensepath::discrete {

/// One multi-source step from `node`; `degenerate` is set when F vanished.
Move MultiSourceMove(const TreeModel& model, const NodeState& node, bool special_case,
                     bool* degenerate);

class PotentialMultiPlanner : public PlannerWithOptions<GreedyOptions> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

}  // namespace sensepath::discrete

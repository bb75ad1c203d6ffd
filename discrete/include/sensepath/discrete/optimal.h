#pragma once
// `optimal` (beyond the thesis): an exact search over the same path tree as LRTA* (same
// children, look-back pruning and sensing rule) that returns the minimum-step path of the tree
// and proves it.
//
// Search: A* on the tree (a tree, so no duplicate detection) with a bucket queue on
// f = g + h (integer steps), last-in-first-out inside a bucket so ties go deepest first. The
// potential-single path gives the initial upper bound U; only children with f < U are kept, a
// child that senses every target lowers U, and the search stops when no open node has f < U:
// U is then the minimum (every path shorter than U would pass an open node with f < U, since h
// never overestimates). Nodes live in an append-only arena (parent index, no allocation per
// node).
//
// Heuristic (admissible, in steps), for the unsensed targets i of a node:
//   V_i = SensingTable::Steps(look-back state, target i in the node's body frame), a lower
//         bound on the steps to sense target i alone (see sensing_table.h);
//   D_ij = steps between sensing i and sensing j >= ceil((|t_i - t_j| - 2 reach) / dS)
//         (one less with sensing along steps): the vehicle is within `reach` of each target
//         when it senses it and moves at most dS per step;
//   h = max( max_i V_i, min_f (V_f + P(unsensed, f)) ), P(S, f) the shortest path through all
//         of S from f in the D metric (Held-Karp, once per scenario): whichever target is sensed
//         first, the others follow at least the D distances in some order.
// Both terms are lower bounds on the steps left, so their max is.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"
#include "sensepath/discrete/tree.h"

namespace sensepath::discrete {

struct OptimalOptions {
  std::string sensing = "nodes";  ///< nodes | along
  std::string tree = "auto";      ///< auto | pruned | full
  double table_cell = 0.01;       ///< SensingTable raster cell, turn radii (17 ft at 1700 ft)
  double table_extent = 4.0;      ///< SensingTable half-width, turn radii
  bool order_bound = true;        ///< add the Held-Karp order term to the heuristic
  bool special_case = true;       ///< seed path: §3.1.4 rule
  int max_depth = 500;            ///< depth bound when the seed path fails

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

class OptimalPlanner : public PlannerWithOptions<OptimalOptions> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

}  // namespace sensepath::discrete

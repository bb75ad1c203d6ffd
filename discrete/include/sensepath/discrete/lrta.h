#pragma once
// LRTA* tree search (thesis §3.5, Algorithm 3) and NILRTA* (§3.5.4).
//
// The search keeps the explored part of the path tree in an arena (chunked, huge pages, a free
// list of three-sibling blocks, links as indices; no allocation per node; 44 bytes a node: the
// children's links and heuristics, a prefetch hint and the sensed set; pose and look-back are
// recomputed on the way down from the root). Each
// trial starts at the root and repeatedly moves to the child of least heuristic, updating the
// node's heuristic to dS + min_j h_j (LRTA*'s learning rule). As the prose of §3.5.3 says:
//  - the potential-single path (§3.3.1) runs first, so a feasible path exists at any moment;
//  - a node at depth >= bestcount, or whose children all hold h = infinity (a dead end), is
//    terminated: its children are deleted and its h set to infinity, which propagates dead
//    ends up the tree;
//  - a child is culled when h + depth dS > bestcount dS (cull=prose) or, as the listing does,
//    when h + (count - 1) dS > bestcount dS with count the parent's depth (cull=listing);
//  - ties between children of equal h are broken by the seeded generator, in the listing's way
//    (a chain of running minima over children L, R, S; one uniform draw per move);
//  - lrta stops when a whole trial changed no heuristic (delta h = 0, §3.5.4), nilrta also
//    after run_limit trials without a shorter path.
// Heuristics are whole units of R_t / 1700 (the listing's unsigned whole feet at its
// R_t = 1700 ft; the same at any scale), dS truncated to that unit. A root that becomes a dead
// end ends the search (the listing would spin until its cap instead).
// Tree cleaning (§3.5.5, clean_tree): after each improvement every node deeper than the new
// bestcount loses its children and, unless it senses everything, gets h = infinity.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"
#include "sensepath/discrete/tree.h"

namespace sensepath::discrete {

struct LrtaOptions {
  std::string sensing = "nodes";     ///< nodes | along
  std::string tree = "auto";         ///< auto | pruned | full
  std::string heuristic = "near";    ///< far | near | listing | table (see heuristic.h)
  std::string cull = "prose";        ///< prose | listing
  std::string stop = "converge";     ///< converge (lrta) | run_limit (nilrta)
  int run_limit = 10000;             ///< nilrta: trials without improvement
  int max_depth = 500;               ///< depth bound when the seed path fails
  bool clean_tree = false;           ///< §3.5.5
  bool special_case = true;          ///< seed path: §3.1.4 rule
  double table_cell = 0.01;          ///< heuristic=table: raster cell, turn radii

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

class LrtaPlanner : public PlannerWithOptions<LrtaOptions> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

}  // namespace sensepath::discrete

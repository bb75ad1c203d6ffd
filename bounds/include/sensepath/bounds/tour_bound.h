#pragma once
// A certified lower bound on the length of every flyable path that senses all targets of a
// scenario: open paths from the start pose (the thesis's problem), closed tours through a given
// start, and closed tours with a free start (the Dubins TSP with neighbourhoods); targets sensed
// by a footprint (rectangle or polygon), a disk sensor, or their own disk regions.
//
// Why it is a lower bound. Let P be any path that senses every target and S_i target i's
// sensing set in configuration space. Targets the start already senses are dropped (a
// relaxation). Every other target is first sensed where P enters S_i from outside, on the
// boundary of S_i: for a footprint, with the target on an edge it can cross inward (in the body
// frame the target moves at (-1 + u b_y, -u b_x) for turn rate |u| <= 1/rho, so an edge whose
// outward normal n has -n_x >= max |n x b| / rho over the edge, the thesis rectangle's rear
// edge (n = (-1, 0)), is never crossed inward); for a disk
// (sensor or region), on its circle with the heading pointing into it or along it (the distance
// to the centre does not grow there). The entries occur along P in some order, and the piece of
// P between two consecutive entries is a path between them, so |P| >= the sum of the Dubins
// distances between consecutive entries (from the start; back to the start for a closed tour;
// cyclically for a free start). A closed tour with a free start need not enter a set it never
// leaves; it lies inside S_i only if S_i's positions hold a closed curve of curvature at most
// 1/rho, which needs their reach (footprint reach or disk radius) to be at least rho (at the
// curve's point farthest from the target its curvature is at least 1 / that distance), and it
// meets every other set, so that set's position disk meets every other's; such a tour is at
// least 2 pi rho long (Fenchel: a closed curve turns at least 2 pi), so the bound is capped at
// 2 pi rho when a set is that large and that central.
// Each boundary is partitioned into cells (a piece of the boundary times a heading interval, its
// positions inside a disk; CellGeometry), every entry lies in some cell, and EdgeLowerBound
// bounds the Dubins distance between any two cells from below. The least total over orders and
// cells (the relaxed generalized TSP, solved exactly by best-first search; its least open bound
// when stopped early) is therefore a lower bound. An edge starts at the interval bound and is
// raised by the branch and bound when a relaxed optimum (or, with a given start, one of the next
// shortest relaxed tours) runs through it (both bound the same cell pair), so every solve gives
// a bound; with a given start a relaxed optimum with such
// loose edges is tightened and solved again (finitely often: each pass tightens one of
// finitely many edges) before refinement splits its cells; a child cell's edges keep at least
// their parent's bound, so the bound never decreases.
// For a free start the relaxed tour is solved once per cell f of one set (the tour's first),
// each run skipping states at g + h >= T, T a margin above the best tour so far and at most a
// ceiling C a margin above the last round's bound (h the admissible completion): every tour
// from f is then at least min(the best found from f, T at the run's end), since T only falls,
// and the relaxed optimum at least min(best found, C) (runs that find nothing below C are
// repeated with C higher). That value stays a bound on every tour from f, and from its
// children, in later rounds (edges only rise, cells only shrink), so a later round skips the
// cells whose bound is at least its best tour so far: the relaxed optimum is unchanged.
// With an upper bound U, the length of a path that senses every target, the bound is
// min(relaxed optimum, U), and with a given start cells are also dropped when every relaxed
// tour through them is at least U (the dynamic programme's least cost of reaching the cell plus
// an admissible, consistent completion: each unvisited set entered by its least edge from the
// last set or another unvisited one). Valid: take an
// optimal path P and the cells holding its entries. If all are kept, the relaxed optimum is at
// most |P|; if one was dropped, |P| is at least its relaxed tour, at least U >= |P|, so U = |P|.
// Either way the bound is at most |P|; it never decreases, since dropping cells only removes
// tours. U may fall during the run (the bound's own path below; cells dropped against an earlier
// U' >= U stay valid: |P| >= U' >= U), and it is always a real path's length.
// With a given start the bound also flies its own path through configurations of each relaxed
// optimum's cells (any configuration of a sensing set senses its target), and a shorter one than
// U, once re-flown and checked to sense every target (core/sense.h), becomes U.
// An open path's last cell has a single edge, into it: once that edge's branch and bound has
// closed to its tolerance it is the least length into the whole cell (but for the tolerance), and
// the cell is not split further for that tour (splitting never lowers a bound, so this only
// saves cells). (A planner's path senses with the 1e-6 slack of core/sense.h, so with its length as U
// the bound holds to that slack.)

#include <limits>
#include <string>
#include <vector>

#include "sensepath/bounds/edge_bound.h"
#include "sensepath/core/options.h"
#include "sensepath/core/path.h"
#include "sensepath/core/plan_result.h"
#include "sensepath/core/scenario.h"

namespace sensepath::bounds {

struct TourBoundOptions {
  int arc_pieces = 2;       ///< pieces of a disk's circle in the first partition
  int beta_pieces = 2;      ///< beta intervals (ArcCell) per arc piece in the first partition
  int edge_pieces = 1;      ///< pieces of each footprint edge in the first partition
  int heading_pieces = 4;   ///< heading intervals per footprint piece in the first partition
  /// Stop once upper / lower - 1 is at most this (with an upper bound given).
  double gap_tolerance = 1e-3;
  /// Refinement rounds, each splitting the cells of a relaxed optimum (the stop when no upper
  /// bound is given).
  int max_rounds = 2000;
  int max_cells = 3000;     ///< cells over all targets (memory: their edges, max_cells^2)
  /// States of one relaxed tour search; a search stopped there still gives a valid bound.
  int64_t max_states = 2000000;
  EdgeBoundOptions edge;

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

struct ProgressPoint {
  double time_s = 0.0;
  double lower_bound = 0.0;
  double upper_bound = std::numeric_limits<double>::infinity();
};

struct TourBound {
  /// kOk: the gap closed to gap_tolerance (or the start senses every target); otherwise the
  /// limit that stopped it: kTimeLimit, kStepLimit (rounds, or the free-start cap reached),
  /// kNodeLimit (cells or search states), kMemoryLimit (the edge tables or a relaxed search
  /// would outgrow the memory limit); kInvalidInput with `message` for bad input.
  PlanStatus status = PlanStatus::kOk;
  std::string message;
  double lower_bound = 0.0;
  double upper_bound = std::numeric_limits<double>::infinity();
  /// The bound's own path (through configurations of a relaxed optimum's cells) when it is
  /// shorter than the upper bound given: it senses every target, and its length is
  /// `upper_bound`. Empty otherwise.
  Path upper_path;
  std::vector<int> order;  ///< targets in the relaxed optimum's order
  int rounds = 0;          ///< refinement rounds (solves that only tightened edges not counted)
  int cells = 0;           ///< live cells at the end
  std::vector<ProgressPoint> progress;  ///< one point per round that raised the bound
};

/// Lower bound for `scenario`, refined until the gap to `upper_bound` closes, `time_limit_s`
/// passes, or a limit of `options` is reached. `upper_bound` must be the length of a path that
/// senses every target (or infinity): the bound never exceeds it, and cells that cannot hold a
/// shorter path are dropped (header). Its edge tables and relaxed searches stay within
/// `memory_limit_mb` (0: DefaultMemoryLimitMb(), as for a plan); the bound reached so far is kept.
/// Never throws.
TourBound TourLowerBound(const Scenario& scenario, const TourBoundOptions& options = {},
                         double upper_bound = std::numeric_limits<double>::infinity(),
                         double time_limit_s = std::numeric_limits<double>::infinity(),
                         double memory_limit_mb = 0.0);

/// upper / lower - 1, how far a path of length `upper` lies above the bound `lower`: 0 when both
/// are 0 (the start senses every target); NaN when `upper` is not finite or only `lower` is 0.
double RelativeGap(double upper, double lower);

}  // namespace sensepath::bounds

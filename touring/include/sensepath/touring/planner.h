#pragma once
// `touring`: the shortest sensing path or tour in the continuum of sensing configurations.
// Each target's sensing set is sampled on its boundary (headings x boundary positions), every
// pair of samples is costed with the batch Dubins kernel, and orders and samples are searched
// together (sample_graph.h: the exact programme while it fits, else a large-neighbourhood
// search). The best route is then refined with its order fixed: around every visit a 3 x 3
// grid of headings and boundary positions is resampled, the best choice over all visits at
// once is a layered shortest path, and the grid shrinks by half whenever it brings nothing,
// down to `min_step_rad`. A target the search leaves to be sensed in passing (a leg between two
// visits crosses its set) is not resampled: it stays where the leg senses it, a step whose legs
// miss it puts the two visits around it back, and the flown path goes through the leg rather
// than to it. Two more local refinements follow, for the targets a shortest path
// senses in passing on a leg between two others, where the chain through boundary
// configurations is a kink the grid cannot leave. Pass (open paths and closed tours with a
// start) drops every visit that the Dubins leg through its neighbours senses anyway and
// resamples the rest as above, a leg admissible only while it still senses the targets first
// sensed on it. Polish (open paths) takes the route's path as turns and straights and searches
// their lengths (each alone and with its next or next but one), the path ending where it first
// senses every target, so that the sensing order and the legs' shapes change freely. Each gives
// back the sensing configurations of its path, whose chain of Dubins paths is no longer; the
// three repeat while they gain. The search chose the order on sampled costs, which refinement
// changes, so the order is then searched again on the refined route (Reorder): moves of one to
// three consecutive visits elsewhere (reversed too, on disks) and reversals of longer runs in
// place (2-opt), the `reorder_candidates` best by the legs they change each refined around
// where they act, the first shorter one taken and refined in full, until none gains; a visit
// the leg between its neighbours senses anyway is dropped. The next `elite_routes` (at most
// one per target) shortest distinct orders each large-neighbourhood search met, and in the
// first round the best routes of `restarts` further searches from the first route, are refined
// and reordered too, and the shortest that flies is kept (both only from `wide_min_targets`
// targets on, where the search's own route is not enough). The refined visits join the samples,
// with the configurations at which a turn or a turn and a straight leaving each visit first
// senses the next targets (and, from
// the start, every target: Problem::Probe), and the search runs again, until a round shortens
// the route by less than `tolerance`. From `wide_min_targets` targets on, an iterated local
// search then kicks the refined route (a few nearby visits taken out and put back where they
// add least, then refined and reordered; kept when shorter), since Reorder's single moves
// cannot leave an order whose better neighbours lie several moves away. The planner ends
// (status ok) when `kick_patience` kicks in a row gain nothing or they took `kick_time_share`
// of the time before them, or at the time limit with the best route so far (status time_limit).
//
// Open paths first take the exact discrete tree search (discrete/optimal.h, at the run's
// step, sensing at the nodes and then along the steps in the time left, the shorter) as a seed: where its path first senses each target is a sensing configuration, and the
// Dubins paths joining them in that order are no longer than the tree's path between them, so
// the route through them, which joins the samples, is no longer than the tree's optimum. This
// matters most where one leg senses several targets in passing, which the chain of boundary
// samples alone finds only by chance.
//
// details: "method" (exact | lns: the first round's search), "headings" and "positions" sampled per set, "samples" (in
// the graph at the end), "rounds", "refinement_steps", "lns_iterations", "reorder_moves" (moves
// Reorder took), "kicks" and "kick_gains" (kicks made, and those that gained more than `tolerance`), "tree_seed_length" (the seed's
// route, when there is one), "order" and
// "configurations" (the sensing configuration [x, y, heading] of each visit, in order).
// With `bound`, also the certified lower bound of bounds/tour_bound.h with the path's length as
// its upper bound, run after the path in the time left: "lower_bound" (scenario units; null when
// skipped), "upper_bound" (the path's length; null if the path does not sense every target),
// "gap" (upper / lower - 1, null without both), "bound_status", "bound_rounds", and
// "bound_message" when the bound says why it stopped or was skipped.

#include <cstdint>
#include <string>

#include "sensepath/bounds/tour_bound.h"
#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"

namespace sensepath::touring {

struct TouringOptions {
  int headings = 12;    ///< headings sampled per sensing set
  int positions = 12;   ///< boundary positions sampled per sensing set
  /// Most samples over all sets; beyond it headings and positions shrink by the same factor
  /// (to no fewer than 4 each), since the table of pair costs grows as its square.
  int64_t max_samples = 2400;
  /// The exact programme runs while it needs at most this many operations (about 1 ns each).
  double exact_max_operations = 3e8;
  /// Turns probed from the start and from every visit (Problem::Probe; 0 = none).
  int probes = 36;
  int probe_ahead = 3;  ///< targets after each visit (in the route's order) its probes look for
  int lns_remove = 8;  ///< most visits removed and reinserted per search iteration
  /// A search trial cools over this many iterations per target (sample_graph.h: LnsOptions).
  int64_t lns_iterations = 60;
  int lns_trials = 4;  ///< search trials in the first round (later rounds: one)
  double lns_temperature = 0.1;  ///< starting temperature of a trial, relative to the length
  /// After each refinement, the order is searched again on the refined route: per pass, this
  /// many moves of one to three visits elsewhere (best first by the legs they change) are
  /// refined around where they act, and the first shorter one is taken (0 = none).
  int reorder_candidates = 40;
  /// Besides its best, each large-neighbourhood search keeps this many (and at most one per
  /// target, so that few targets stay quick) of the shortest routes of distinct orders it met;
  /// each is refined and reordered too, and the shortest that flies is kept (sampled costs
  /// rank orders only roughly).
  int elite_routes = 24;
  /// The first round's large-neighbourhood search runs this many more times from the first
  /// route, each with its own random draws, refined and reordered; the shortest route that
  /// flies is kept (none when the exact programme serves).
  int restarts = 2;
  /// `elite_routes`, `restarts` and the kicks apply only to problems of at least this many targets. On
  /// the DTSPN instances of 6 to 20 regions the search's own route, refined and reordered, is
  /// within 0.03 % of the best published tours on average for every n at 1.2 s mean or less;
  /// both together gained at most 0.02 % there, at ten times the time (14 s mean at 18
  /// regions). On 8 thesis targets they changed nothing. At 25 regions they take the mean
  /// below the published tours (README, DTSPN).
  int wide_min_targets = 21;
  /// Once the rounds end (from `wide_min_targets` targets on), an iterated local search on the
  /// refined route: each kick takes out 2 to `kick_remove` visits near one another and puts
  /// them back where they add least, then refines and reorders (as after a search); the
  /// result is kept if it is shorter and flies. Kicks end after `kick_patience` in a row gain
  /// less than `tolerance` (0 = no kicks), or once they have taken `kick_time_share` of the
  /// time the plan took before them.
  int kick_patience = 30;
  int kick_remove = 6;
  double kick_time_share = 0.4;
  double min_step_rad = 1e-7;  ///< refinement ends when the heading step falls below this
  double tolerance = 1e-6;     ///< a round improving the length by less (relative) ends the plan
  int max_rounds = 20;         ///< rounds of search + refinement (status evaluation_limit beyond)
  /// Boundary configurations lie this fraction of the set's size inside it (see Problem).
  double inset = 1e-6;
  /// Seed open paths with the first sensing configurations of the exact tree search's path.
  bool tree_seed = true;
  /// Most wall time the seed's tree search may take (s), and at most a quarter of the time
  /// limit; it stops with its best path so far. On 8 thesis targets at 400 ft it needs more
  /// than 0.5 s on 4 scenarios in 100 (more than 1.5 s on 2), and without the seed touring took
  /// another order on one of them, 11 % longer than the tree.
  double tree_seed_time_s = 1.5;
  /// After the path, bound every path's length from below (bounds/tour_bound.h) with the
  /// path's length as upper bound, so a run reports how far it can be from the optimum.
  bool bound = false;
  /// Most wall time of the bound (s, at least 1 ms), and never beyond the run's time limit: the bound
  /// takes what the path left, and is skipped when nothing is left.
  double bound_time_s = 10.0;
  /// The bound's own options, declared under "bound." (bound.max_cells=..., as `sensepath
  /// bound --opt max_cells=...`).
  bounds::TourBoundOptions bound_options;

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

class TouringPlanner : public PlannerWithOptions<TouringOptions> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
  void AddBound(const Scenario& scenario, const PlanOptions& options, const Budget& budget, bool senses,
                PlanResult& result) const;
};

}  // namespace sensepath::touring

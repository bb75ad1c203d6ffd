#pragma once
// Ipopt behind the search interface (thesis §2.2.4, the fmincon of its day): from the best
// point of a coarse grid, an interior-point search with a quasi-Newton (L-BFGS) Hessian and
// the objective's own gradient where it has one, else central differences of step fd_step.
// The string length is discontinuous where the Dubins word changes (§2.2.3), so Ipopt may stop
// at a local minimum or on a discontinuity; its return status is reported in details. On a kink
// its tolerance on the gradient is never met and it would run to max_iterations, so the search
// also ends, converged, when `stall_iterations` iterations in a row improve the objective by
// less than `stall_tol` of it (details: ipopt_status "Objective_Stalled"). Few iterations suffice:
// on the README's constrained-end table the default stall test (3 iterations under 1e-4) ends
// Ipopt after some 8 iterations per order, in a tenth of the time of running to Ipopt's own test
// or 100 iterations, for strings 0.6 % longer.
// One Ipopt application per problem size and `history` is built once in a process and
// re-solves every later problem (ReOptimizeTNLP): building it cost more than a small solve.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

struct Ipopt {
  struct Options {
    double fd_step = 1e-6;         ///< rad, central differences (objectives without a gradient)
    int max_iterations = 100;
    double tol = 1e-8;
    double start_step_deg = 30.0;  ///< coarse grid giving the start point
    int stall_iterations = 3;      ///< 0: never stop on a stalled objective
    double stall_tol = 1e-4;       ///< relative
    int history = 1;               ///< L-BFGS pairs (Ipopt's limited_memory_max_history)

    void Declare(OptionSet& set);
    bool IsValid(std::string* error) const { return true; }
  };
  static SearchReport Run(const Options& options, Evaluator& eval, uint64_t seed);
};

/// Ipopt alone from `start` (Ipopt::Run's second stage).
SearchReport IpoptFrom(const Ipopt::Options& options, Evaluator& eval,
                       const std::vector<double>& start);

}  // namespace sensepath::search

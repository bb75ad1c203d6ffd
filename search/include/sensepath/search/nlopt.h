#pragma once
// NLopt behind the search interface (thesis §2.2.4: "any optimization technique may be
// applied"): any NLopt algorithm by its own name (GN_DIRECT_L, LN_BOBYQA, GN_CRS2_LM,
// G_MLSL_LDS, LD_SLSQP, ...), optionally followed by a local polish from the global result.
// The LD_/GD_ algorithms get the objective's own gradient when it has one, else central
// differences.

#include <cstdint>
#include <string>

#include "sensepath/core/options.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

struct Nlopt {
  struct Options {
    std::string algorithm = "GN_DIRECT_L";
    std::string local_algorithm = "LN_BOBYQA";  ///< "none": no polish; also MLSL's local optimizer
    int64_t max_evaluations = 2000;             ///< global stage, per order
    int64_t local_evaluations = 500;            ///< polish, per order
    double x_tol = 1e-8;                        ///< absolute, in the variables' unit (rad)
    double start_step_deg = 30.0;               ///< a local algorithm's start grid
    int starts = 3;                             ///< a local algorithm's runs, per order

    void Declare(OptionSet& set);
    bool IsValid(std::string* error) const;
  };
  /// Central-difference step where the objective has no gradient (rad).
  static constexpr double kFdStep = 1e-6;
  /// Seeds NLopt's stochastic algorithms (CRS, MLSL, ...).
  static SearchReport Run(const Options& options, Evaluator& eval, uint64_t seed);
};

/// Throws InputError naming an unknown algorithm ("none" is allowed for local_algorithm).
void CheckNloptAlgorithm(const std::string& name, const std::string& key);

}  // namespace sensepath::search

#include "sensepath/search/nlopt.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/search/grid.h"

namespace sensepath::search {

namespace {

nlopt::algorithm Algorithm(const std::string& name, const std::string& key) {
  const int a = nlopt_algorithm_from_string(name.c_str());
  if (a < 0 || a >= NLOPT_NUM_ALGORITHMS)
    throw InputError(key + ": unknown NLopt algorithm '" + name +
                     "' (NLopt names, e.g. GN_DIRECT_L, LN_BOBYQA, GN_CRS2_LM, G_MLSL_LDS)");
  return static_cast<nlopt::algorithm>(a);
}

// Derivative-free algorithms never ask for a gradient.
double Callback(unsigned n, const double* x, double* grad, void* data) {
  auto* eval = static_cast<Evaluator*>(data);
  const std::vector<double> p(x, x + n);
  const double v = grad ? eval->ValueAndGradient(p, Nlopt::kFdStep, grad) : (*eval)(p);
  if (eval->stopped()) throw nlopt::forced_stop();
  return std::isfinite(v) ? v : 1e300;
}

// Runs one optimizer; returns NLopt's result name.
std::string Optimize(nlopt::opt& opt, Evaluator& eval, std::vector<double> x) {
  opt.set_min_objective(Callback, &eval);
  double f = 0.0;
  try {
    return nlopt_result_to_string(static_cast<nlopt_result>(opt.optimize(x, f)));
  } catch (const nlopt::forced_stop&) {
    return "FORCED_STOP";
  } catch (const nlopt::roundoff_limited&) {
    return "ROUNDOFF_LIMITED";
  } catch (const std::invalid_argument& e) {
    return std::string("INVALID_ARGS: ") + e.what();
  } catch (const std::runtime_error& e) {
    return std::string("FAILURE: ") + e.what();
  }
}

// A stage that ended at its evaluation budget did not converge: say so, naming the option.
void NoteBudget(const std::string& result, const std::string& key, int64_t budget,
                const std::string& algorithm, SearchReport& report) {
  if (result != "MAXEVAL_REACHED") return;
  report.status = PlanStatus::kEvaluationLimit;
  report.message += (report.message.empty() ? "" : "; ") + key + " (" + std::to_string(budget) +
                    ") reached by " + algorithm;
}

}  // namespace

void CheckNloptAlgorithm(const std::string& name, const std::string& key) {
  if (name == "none" && key == "local_algorithm") return;
  Algorithm(name, key);
}

void Nlopt::Options::Declare(OptionSet& set) {
  set.Add("algorithm", &algorithm, "NLopt algorithm name (GN_DIRECT_L, GN_CRS2_LM, G_MLSL_LDS, LN_BOBYQA, ...)");
  set.Add("local_algorithm", &local_algorithm, "local polish and MLSL's local optimizer, or none");
  set.Add("max_evaluations", &max_evaluations, "evaluation budget of the global stage, per order", 1);
  set.Add("local_evaluations", &local_evaluations, "evaluation budget of the polish, per order", 1);
  set.Add("x_tol", &x_tol, "absolute heading tolerance (rad)", 0.0);
  set.Add("start_step_deg", &start_step_deg,
          "a local algorithm (LN_, LD_) starts from a grid of this step (degrees)", 1e-3, 360.0);
  set.Add("starts", &starts, "a local algorithm runs from this many best grid points", 1, 1000);
}

bool Nlopt::Options::IsValid(std::string* error) const {
  try {
    CheckNloptAlgorithm(algorithm, "algorithm");
    CheckNloptAlgorithm(local_algorithm, "local_algorithm");
  } catch (const InputError& e) {
    *error = e.what();
    return false;
  }
  return true;
}

SearchReport Nlopt::Run(const Options& o, Evaluator& eval, uint64_t seed) {
  SearchReport report;
  const int d = eval.dim();
  if (d == 0) return GridSearch(eval, 1);
  const nlopt::algorithm global = Algorithm(o.algorithm, "algorithm");
  const bool polish = o.local_algorithm != "none";
  const nlopt::algorithm local = polish ? Algorithm(o.local_algorithm, "local_algorithm")
                                        : nlopt::LN_BOBYQA;
  nlopt::srand(seed);
  const SearchBounds& b = eval.bounds();

  nlopt::opt opt(global, d);
  opt.set_lower_bounds(b.lower);
  opt.set_upper_bounds(b.upper);
  opt.set_maxeval(static_cast<int>(o.max_evaluations));
  opt.set_xtol_abs(o.x_tol);
  nlopt::opt sub(local, d);  // MLSL and friends need a local optimizer
  sub.set_xtol_abs(o.x_tol);
  sub.set_maxeval(static_cast<int>(std::max<int64_t>(1, o.local_evaluations)));
  opt.set_local_optimizer(sub);
  const int64_t before = eval.evaluations();
  report.details["algorithm"] = o.algorithm;
  if (o.algorithm.rfind("L", 0) == 0) {
    // A local algorithm: from the `starts` best points of a coarse grid, each run in a box of
    // +- pi around its start (f wraps the variables).
    std::vector<std::pair<double, std::vector<double>>> best;  // ascending f
    GridSearch(eval, std::max(1, static_cast<int>(std::ceil(360.0 / o.start_step_deg - 1e-9))),
               [&](const std::vector<double>& x, double f) {
                 if (static_cast<int>(best.size()) == o.starts && !(f < best.back().first)) return;
                 auto at = std::upper_bound(best.begin(), best.end(), f,
                                            [](double v, const auto& e) { return v < e.first; });
                 best.insert(at, {f, x});
                 if (static_cast<int>(best.size()) > o.starts) best.pop_back();
               });
    report.details["start_grid_evaluations"] = eval.evaluations() - before;
    nlohmann::json results = nlohmann::json::array();
    for (const auto& [f, start] : best) {
      if (eval.stopped()) break;
      std::vector<double> lo(d), hi(d);
      for (int i = 0; i < d; ++i) {
        lo[i] = b.periodic ? start[i] - kPi : b.lower[i];
        hi[i] = b.periodic ? start[i] + kPi : b.upper[i];
      }
      opt.set_lower_bounds(lo);
      opt.set_upper_bounds(hi);
      const std::string result = Optimize(opt, eval, start);
      results.push_back(result);
      NoteBudget(result, "max_evaluations", o.max_evaluations, o.algorithm, report);
    }
    report.details["result"] = results;
  } else {
    std::vector<double> x0(d);
    for (int i = 0; i < d; ++i) x0[i] = 0.5 * (b.lower[i] + b.upper[i]);
    const std::string result = Optimize(opt, eval, x0);
    report.details["result"] = result;
    // DIRECT and the other global algorithms have no convergence test of their own at the
    // usual tolerances: reaching max_evaluations is how they stop, and it is said so.
    NoteBudget(result, "max_evaluations", o.max_evaluations, o.algorithm, report);
  }
  report.details["evaluations_global"] = eval.evaluations() - before;
  report.iterations = 1;

  if (polish && !eval.stopped() && !eval.best_x().empty()) {
    // The polish may cross 0/2*pi: its box is the best point +- pi (f wraps headings).
    nlopt::opt lopt(local, d);
    std::vector<double> lo(d), hi(d);
    const std::vector<double> start = eval.best_x();
    for (int i = 0; i < d; ++i) {
      lo[i] = b.periodic ? start[i] - kPi : b.lower[i];
      hi[i] = b.periodic ? start[i] + kPi : b.upper[i];
    }
    lopt.set_lower_bounds(lo);
    lopt.set_upper_bounds(hi);
    lopt.set_maxeval(static_cast<int>(std::max<int64_t>(1, o.local_evaluations)));
    lopt.set_xtol_abs(o.x_tol);
    const int64_t mid = eval.evaluations();
    report.details["local_algorithm"] = o.local_algorithm;
    const std::string local_result = Optimize(lopt, eval, start);
    report.details["local_result"] = local_result;
    NoteBudget(local_result, "local_evaluations", o.local_evaluations, o.local_algorithm, report);
    report.details["evaluations_local"] = eval.evaluations() - mid;
    report.iterations = 2;
  }
  return report;
}

}  // namespace sensepath::search

// NLopt behind the generic search interface (thesis §2.2.4: "any optimization technique may be
// applied"). The algorithm is chosen by NLopt's own name.
#include <nlopt.hpp>

#include <cmath>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/dubins/search.h"

namespace sensepath::dubins {

namespace {

nlopt::algorithm Algorithm(const std::string& name, const std::string& key) {
  const int a = nlopt_algorithm_from_string(name.c_str());
  if (a < 0 || a >= NLOPT_NUM_ALGORITHMS)
    throw InputError(key + ": unknown NLopt algorithm '" + name +
                     "' (NLopt names, e.g. GN_DIRECT_L, LN_BOBYQA, GN_CRS2_LM, G_MLSL_LDS)");
  return static_cast<nlopt::algorithm>(a);
}

struct Context {
  Evaluator* eval;
  double fd_step;
};

// Derivative-free algorithms never ask for a gradient; for the LD_/GD_ ones it is a central
// finite difference (2 d evaluations).
double Callback(unsigned n, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  const std::vector<double> p(x, x + n);
  const double v = (*ctx->eval)(p);
  if (grad) CentralDifferenceGradient(*ctx->eval, p, ctx->fd_step, grad);
  if (ctx->eval->stopped()) throw nlopt::forced_stop();
  return std::isfinite(v) ? v : 1e300;
}

// Runs one optimizer; returns NLopt's result name.
std::string Run(nlopt::opt& opt, Context& ctx, std::vector<double> x) {
  opt.set_min_objective(Callback, &ctx);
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

}  // namespace

void CheckNloptAlgorithm(const std::string& name, const std::string& key) {
  if (name == "none" && key == "local_algorithm") return;
  Algorithm(name, key);
}

SearchReport NloptSearch(Evaluator& eval, const NloptOptions& o) {
  SearchReport report;
  const int d = eval.dim();
  if (d == 0) return GridSearch(eval, 1);
  const nlopt::algorithm global = Algorithm(o.algorithm, "algorithm");
  const bool polish = o.local_algorithm != "none";
  const nlopt::algorithm local = polish ? Algorithm(o.local_algorithm, "local_algorithm")
                                        : nlopt::LN_BOBYQA;
  nlopt::srand(o.seed);  // NLopt's stochastic algorithms (CRS, MLSL, ...) draw from it
  Context ctx{&eval, 1e-6};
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
  std::vector<double> x0(d);
  for (int i = 0; i < d; ++i) x0[i] = 0.5 * (b.lower[i] + b.upper[i]);
  const int64_t before = eval.evaluations();
  report.details["algorithm"] = o.algorithm;
  const std::string result = Run(opt, ctx, x0);
  report.details["result"] = result;
  // DIRECT and the other global algorithms have no convergence test of their own at the usual
  // tolerances: reaching max_evaluations is how they stop, and it is said so.
  if (result == "MAXEVAL_REACHED") {
    report.status = PlanStatus::kEvaluationLimit;
    report.message = "max_evaluations (" + std::to_string(o.max_evaluations) + ") reached by " +
                     o.algorithm;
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
    const std::string local_result = Run(lopt, ctx, start);
    report.details["local_result"] = local_result;
    if (local_result == "MAXEVAL_REACHED") {
      report.status = PlanStatus::kEvaluationLimit;
      report.message += std::string(report.message.empty() ? "" : "; ") + "local_evaluations (" +
                        std::to_string(o.local_evaluations) + ") reached by " + o.local_algorithm;
    }
    report.details["evaluations_local"] = eval.evaluations() - mid;
    report.iterations = 2;
  }
  return report;
}

}  // namespace sensepath::dubins

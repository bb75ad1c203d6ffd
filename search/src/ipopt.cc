#include "sensepath/search/ipopt.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "sensepath/core/angle.h"
#include "sensepath/search/grid.h"

namespace sensepath::search {

namespace {

using ::Ipopt::Index;
using ::Ipopt::Number;

class ObjectiveNlp : public ::Ipopt::TNLP {
 public:
  ObjectiveNlp(Evaluator& eval, double fd_step, std::vector<double> start, double scale,
               int stall_iterations, double stall_tol)
      : eval_(eval), fd_step_(fd_step), start_(std::move(start)), scale_(scale),
        stall_iterations_(stall_iterations), stall_tol_(stall_tol) {}
  bool stalled() const { return stalled_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = eval_.dim();
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    // Periodic variables: a box of +- pi around the start, so that a minimum across the
    // 0 / 2 pi seam is inside it (f wraps the variables).
    const SearchBounds& b = eval_.bounds();
    for (Index i = 0; i < n; ++i) {
      x_l[i] = b.periodic ? start_[i] - kPi : b.lower[i];
      x_u[i] = b.periodic ? start_[i] + kPi : b.upper[i];
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = start_[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = eval_(std::vector<double>(x, x + n));
    return std::isfinite(obj);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    return eval_.Gradient(std::vector<double>(x, x + n), fd_step_, grad);
  }
  // The objective divided by a length of its own (the best value so far), so that Ipopt sees
  // the same problem in any unit: its default gradient-based scaling acts only on gradients
  // above 100, in whatever unit the lengths are, and so converged differently in feet and in
  // turning radii.
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index, Number*,
                              bool& use_g_scaling, Index, Number*) override {
    obj_scaling = 1.0 / scale_;
    use_x_scaling = false;
    use_g_scaling = false;
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  // The stall test: the best value Ipopt's iterates reached, and iterations since it last
  // improved by more than stall_tol of itself. Returning false asks Ipopt to stop.
  bool intermediate_callback(::Ipopt::AlgorithmMode, Index, Number obj_value, Number, Number, Number,
                             Number, Number, Number, Number, Index, const ::Ipopt::IpoptData*,
                             ::Ipopt::IpoptCalculatedQuantities*) override {
    if (stall_iterations_ <= 0) return true;
    if (obj_value < best_ - stall_tol_ * std::abs(best_)) {
      best_ = obj_value;
      since_ = 0;
    } else if (++since_ >= stall_iterations_) {
      stalled_ = true;
      return false;
    }
    return true;
  }
  void finalize_solution(::Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const ::Ipopt::IpoptData*,
                         ::Ipopt::IpoptCalculatedQuantities*) override {}

 private:
  Evaluator& eval_;
  double fd_step_;
  std::vector<double> start_;
  double scale_;
  int stall_iterations_;
  double stall_tol_;
  double best_ = std::numeric_limits<double>::infinity();
  int since_ = 0;
  bool stalled_ = false;
};

const char* StatusName(::Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case ::Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case ::Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case ::Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case ::Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case ::Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case ::Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case ::Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case ::Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case ::Ipopt::Restoration_Failed: return "Restoration_Failed";
    case ::Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case ::Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case ::Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case ::Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case ::Ipopt::Invalid_Option: return "Invalid_Option";
    case ::Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Internal_Error";
  }
}

}  // namespace

void Ipopt::Options::Declare(OptionSet& set) {
  set.Add("fd_step", &fd_step, "finite-difference step for the gradient (rad)", 1e-12, 1.0);
  set.Add("max_iterations", &max_iterations, "Ipopt max_iter", 1);
  set.Add("tol", &tol, "Ipopt tol", 1e-14, 1.0);
  set.Add("start_step_deg", &start_step_deg, "coarse grid step giving the start point (degrees)",
          1e-3, 360.0);
  set.Add("stall_iterations", &stall_iterations,
          "stop, converged, after this many iterations improving the objective by less than stall_tol (0: never)",
          0, 1000000);
  set.Add("stall_tol", &stall_tol, "relative improvement below which an iteration counts as stalled", 0.0, 1.0);
}

SearchReport Ipopt::Run(const Options& o, Evaluator& eval, uint64_t) {
  GridSearch(eval, std::max(1, static_cast<int>(std::ceil(360.0 / o.start_step_deg - 1e-9))));
  const int64_t grid = eval.evaluations();
  if (eval.stopped()) return {};
  SearchReport r = IpoptFrom(o, eval, eval.best_x());
  r.details["start_grid_evaluations"] = grid;
  return r;
}

SearchReport IpoptFrom(const Ipopt::Options& o, Evaluator& eval, const std::vector<double>& start) {
  SearchReport report;
  if (eval.dim() == 0) return GridSearch(eval, 1);
  // Debian's Ipopt solves its linear systems with the sequential MUMPS, whose Fortran state is
  // global: two solves at once in one process crash (parallel runs of an experiment, Python
  // threads). Ipopt solves are therefore taken one at a time; everything else runs in parallel.
  static std::mutex ipopt_mutex;
  const std::lock_guard<std::mutex> lock(ipopt_mutex);
  ::Ipopt::SmartPtr<::Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  app->Options()->SetNumericValue("tol", o.tol);
  app->Options()->SetStringValue("nlp_scaling_method", "user-scaling");
  ::Ipopt::ApplicationReturnStatus status = app->Initialize();
  bool stalled = false;
  if (status == ::Ipopt::Solve_Succeeded) {
    ObjectiveNlp* raw = new ObjectiveNlp(eval, o.fd_step, eval.Normalize(start),
                                         std::isfinite(eval.best_f()) && eval.best_f() > 0.0 ? eval.best_f() : 1.0,
                                         o.stall_iterations, o.stall_tol);
    ::Ipopt::SmartPtr<::Ipopt::TNLP> nlp = raw;
    status = app->OptimizeTNLP(nlp);
    stalled = raw->stalled();
    if (::Ipopt::IsValid(app->Statistics())) report.iterations = app->Statistics()->IterationCount();
  }
  if (status == ::Ipopt::Maximum_Iterations_Exceeded) {
    report.status = PlanStatus::kEvaluationLimit;
    report.message = "max_iterations (" + std::to_string(o.max_iterations) + ") reached by Ipopt";
  }
  report.details = {{"ipopt_status", stalled ? "Objective_Stalled" : StatusName(status)},
                    {"ipopt_iterations", report.iterations},
                    {"gradient", eval.has_gradient() ? "exact" : "central differences"},
                    {"fd_step", o.fd_step},
                    {"converged", stalled || status == ::Ipopt::Solve_Succeeded ||
                                      status == ::Ipopt::Solved_To_Acceptable_Level}};
  return report;
}

}  // namespace sensepath::search

#include "sensepath/search/ipopt.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>

#include "sensepath/core/angle.h"
#include "sensepath/search/grid.h"

namespace sensepath::search {

namespace {

using ::Ipopt::Index;
using ::Ipopt::Number;

// One problem after another: Ipopt re-solves the same TNLP object (ReOptimizeTNLP), so each
// solve sets the evaluator, start and scale here first.
class ObjectiveNlp : public ::Ipopt::TNLP {
 public:
  explicit ObjectiveNlp(int dim) : dim_(dim) {}
  void Reset(Evaluator& eval, double fd_step, std::vector<double> start, double scale,
             int stall_iterations, double stall_tol) {
    eval_ = &eval;
    fd_step_ = fd_step;
    start_ = std::move(start);
    scale_ = scale;
    stall_iterations_ = stall_iterations;
    stall_tol_ = stall_tol;
    best_ = std::numeric_limits<double>::infinity();
    since_ = 0;
    stalled_ = false;
  }
  bool stalled() const { return stalled_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = dim_;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    // Periodic variables: a box of +- pi around the start, so that a minimum across the
    // 0 / 2 pi seam is inside it (f wraps the variables).
    const SearchBounds& b = eval_->bounds();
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
  // The objective is divided by a length of its own (the best value so far), so that Ipopt
  // sees the same problem in any unit: its tolerances are absolute.
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = (*eval_)(std::vector<double>(x, x + n)) / scale_;
    return std::isfinite(obj);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (!eval_->Gradient(std::vector<double>(x, x + n), fd_step_, grad)) return false;
    for (Index i = 0; i < n; ++i) grad[i] /= scale_;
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
    // (The first iterate always improves on the infinite best; inf - inf would not compare.)
    if (!std::isfinite(best_) || obj_value < best_ - stall_tol_ * std::abs(best_)) {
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
  int dim_;
  Evaluator* eval_ = nullptr;
  double fd_step_ = 0.0;
  std::vector<double> start_;
  double scale_ = 1.0;
  int stall_iterations_ = 0;
  double stall_tol_ = 0.0;
  double best_ = std::numeric_limits<double>::infinity();
  int since_ = 0;
  bool stalled_ = false;
};

// An Ipopt application and its problem, kept for every later solve of the same dimension and
// L-BFGS history: building them (and MUMPS's set-up and tear-down with them) cost more than the
// solve of a small problem, and a re-solve keeps both. A re-solve starts afresh from its own
// start point (tested: the same problem gives the same points whatever came before).
struct Solver {
  ::Ipopt::SmartPtr<::Ipopt::IpoptApplication> app;
  ::Ipopt::SmartPtr<ObjectiveNlp> nlp;
  bool solved = false;  // ReOptimizeTNLP needs one OptimizeTNLP first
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
  set.Add("history", &history,
          "L-BFGS pairs Ipopt keeps for its Hessian (limited_memory_max_history); each costs a linear solve per iteration",
          1, 100);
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
  // Never destroyed: MUMPS's Fortran run time may be gone by the time static objects are.
  static auto* solvers = new std::map<std::pair<int, int>, Solver>;
  Solver& solver = (*solvers)[{eval.dim(), o.history}];
  ::Ipopt::ApplicationReturnStatus status = ::Ipopt::Solve_Succeeded;
  if (::Ipopt::IsNull(solver.app)) {
    solver.app = IpoptApplicationFactory();
    ::Ipopt::OptionsList& opt = *solver.app->Options();
    opt.SetIntegerValue("print_level", 0);
    opt.SetStringValue("sb", "yes");  // no banner
    opt.SetStringValue("hessian_approximation", "limited-memory");
    opt.SetIntegerValue("limited_memory_max_history", o.history);
    opt.SetStringValue("nlp_scaling_method", "none");  // the objective scales itself
    // Each Ipopt iteration costs a few MUMPS calls of some 0.1 ms each, whatever the size, and
    // these options drop calls that a small bound-constrained problem does not need (measured
    // on the README's constrained-end table): the fixed barrier decrease instead of the
    // adaptive one's trial solves, no second-order corrections (they serve constraints), and
    // iterative refinement only when the residual asks for it. Each L-BFGS pair kept costs
    // another solve per iteration.
    opt.SetStringValue("mu_strategy", "monotone");
    opt.SetIntegerValue("max_soc", 0);
    opt.SetIntegerValue("min_refinement_steps", 0);
    // No options file: a stray ipopt.opt in the working directory does not change a plan.
    std::istringstream no_file;
    status = solver.app->Initialize(no_file);
    if (status != ::Ipopt::Solve_Succeeded) solver.app = nullptr;
    solver.nlp = new ObjectiveNlp(eval.dim());
  }
  bool stalled = false;
  if (status == ::Ipopt::Solve_Succeeded) {
    solver.app->Options()->SetIntegerValue("max_iter", o.max_iterations);
    solver.app->Options()->SetNumericValue("tol", o.tol);
    solver.nlp->Reset(eval, o.fd_step, eval.Normalize(start),
                      std::isfinite(eval.best_f()) && eval.best_f() > 0.0 ? eval.best_f() : 1.0,
                      o.stall_iterations, o.stall_tol);
    const ::Ipopt::SmartPtr<::Ipopt::TNLP> nlp = ::Ipopt::GetRawPtr(solver.nlp);
    status = solver.solved ? solver.app->ReOptimizeTNLP(nlp) : solver.app->OptimizeTNLP(nlp);
    // A status from before the algorithm ran (a bad option or problem) leaves nothing to
    // re-solve: the next solve starts afresh.
    solver.solved = status > ::Ipopt::Not_Enough_Degrees_Of_Freedom ||
                    status == ::Ipopt::Invalid_Number_Detected;
    stalled = solver.nlp->stalled();
    if (::Ipopt::IsValid(solver.app->Statistics()))
      report.iterations = solver.app->Statistics()->IterationCount();
    if (!solver.solved) solver.app = nullptr;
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

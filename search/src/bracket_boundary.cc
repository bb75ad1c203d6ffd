#include "sensepath/search/bracket_boundary.h"

#include "sensepath/core/angle.h"
#include "sensepath/search/grid.h"

namespace sensepath::search {

void BracketBoundary::Options::Declare(OptionSet& set) {
  set.Add("initial_step_deg", &initial_step_deg, "coarse grid step (degrees)", 1e-6, 360.0);
  set.Add("min_step_deg", &min_step_deg, "stop when the half interval is below this (degrees)",
          1e-12, 360.0);
  set.Add("max_iterations", &max_iterations, "halving cap", 0);
}

SearchReport BracketBoundary::Run(const Options& o, Evaluator& eval, uint64_t) {
  SearchReport report;
  if (eval.dim() == 0) return GridSearch(eval, 1);
  double h = CoarseGrid(eval, o.initial_step_deg);
  const double min_step = Radians(o.min_step_deg);
  std::vector<double> x;
  while (!eval.stopped() && h / 2 >= min_step) {
    if (report.iterations >= o.max_iterations) {
      report.status = PlanStatus::kEvaluationLimit;
      report.message = "max_iterations (" + std::to_string(o.max_iterations) +
                       " halvings) reached before the half interval fell below min_step_deg";
      break;
    }
    h /= 2;
    const std::vector<double> centre = eval.best_x();
    for (int i = 0; i < eval.dim() && !eval.stopped(); ++i) {
      x = centre;
      x[i] = centre[i] - h;
      eval(x);
      x[i] = centre[i] + h;
      eval(x);
    }
    ++report.iterations;
  }
  report.details = {{"final_half_interval", h}, {"halvings", report.iterations}};
  return report;
}

}  // namespace sensepath::search

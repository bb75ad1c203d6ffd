#include "sensepath/dubins/headings.h"

#include "sensepath/core/unit_frame.h"
#include "sensepath/dubins/dubins_string.h"

namespace sensepath::dubins {

namespace {

class HeadingParameterization : public search::Parameterization {
 public:
  HeadingParameterization(const Scenario& scenario, bool reduced)
      : frame_(scenario),
        problem_(StringProblem::From(frame_.ToUnit(scenario))),
        reduced_(reduced && problem_.size() >= 2) {}

  int targets() const override { return problem_.size(); }
  int dim() const override { return reduced_ ? 1 : problem_.size() - 1; }
  std::string variables() const override { return reduced_ ? "psi1" : "headings"; }
  double origin() const override { return problem_.start.heading; }
  double length_unit() const override { return frame_.unit(); }

  search::Objective For(const std::vector<int>& order) const override {
    // The objective holds its own copy of the problem: it may outlive this object.
    if (reduced_)
      return {[p = problem_, order](const std::vector<double>& x) {
        return ReducedStringLength(p, order, x.at(0));
      }, {}};
    return {[p = problem_, order](const std::vector<double>& x) { return StringLength(p, order, x); },
            [p = problem_, order](const std::vector<double>& x, double* grad) {
              return StringLengthAndGradient(p, order, x, grad);
            }};
  }
  Path PathAt(const std::vector<int>& order, const std::vector<double>& x) const override {
    return frame_.FromUnit(reduced_ ? ReducedStringPath(problem_, order, x[0]) : StringPath(problem_, order, x));
  }
  nlohmann::json Describe(const std::vector<int>& order, const std::vector<double>& x) const override {
    if (!reduced_) return nlohmann::json::object();
    return {{"headings", ReducedHeadings(problem_, order, x[0])}};
  }

 private:
  UnitFrame frame_;
  StringProblem problem_;
  bool reduced_;
};

}  // namespace

std::unique_ptr<search::Parameterization> Headings::Make(const Options&, const Scenario& scenario) {
  return std::make_unique<HeadingParameterization>(scenario, false);
}

std::unique_ptr<search::Parameterization> FirstHeading::Make(const Options&,
                                                             const Scenario& scenario) {
  return std::make_unique<HeadingParameterization>(scenario, true);
}

}  // namespace sensepath::dubins

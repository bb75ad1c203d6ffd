#pragma once
// A parameterization of constrained-end strings (thesis ch. 2): the headings at the targets
// (§2.2, dubins/), the first heading alone (§2.2.3), the linkage angles (§2.3, linkage/), or
// any other. For one scenario it gives, per target order, an objective over dim() periodic
// variables in [0, 2 pi) and the path at a point, so every search method and the order loop
// serve every parameterization. A parameterization type P for the planner template
// (planner.h) has a nested `struct Options` (Declare, IsValid; may be empty) and
//   static std::unique_ptr<Parameterization> Make(const P::Options&, const Scenario&);
// The registry below lets tools that take a parameterization by name (landscapes) build it.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensepath/core/error.h"
#include "sensepath/core/options.h"
#include "sensepath/core/path.h"
#include "sensepath/core/scenario.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

class Parameterization {
 public:
  virtual ~Parameterization() = default;
  /// Targets an order lists.
  virtual int targets() const = 0;
  /// Free variables per order.
  virtual int dim() const = 0;
  /// The key of the winning point in a plan's details ("headings", "psi1", "phi1", ...).
  virtual std::string variables() const = 0;
  /// The string length over the variables for `order`, with its exact gradient when the
  /// parameterization has one (Objective::value_and_gradient).
  virtual Objective For(const std::vector<int>& order) const = 0;
  /// The path of the string at x.
  virtual Path PathAt(const std::vector<int>& order, const std::vector<double>& x) const = 0;
  /// Where every method's grids start: angles from an origin that turns with the scenario (the
  /// start heading, for headings), so that a rotated scenario is searched at the same points
  /// relative to its start and gives the same path, turned. Default: [0, 2 pi).
  virtual double origin() const { return 0.0; }
  /// The objective's lengths are in this unit of the scenario's: the built-in parameterizations
  /// work in turning radii (core/unit_frame.h), so that the searches compare the same numbers
  /// whatever the scenario's unit, and their unit is the turn radius. Reported lengths (the
  /// plan's string_length, traces, landscapes) are multiplied by it; PathAt is in the
  /// scenario's own frame.
  virtual double length_unit() const { return 1.0; }
  /// Extra details of the winning point (merged into the plan's details).
  virtual nlohmann::json Describe(const std::vector<int>& order, const std::vector<double>& x) const {
    return nlohmann::json::object();
  }
};

/// The Options of a parameterization (or method) that has none.
struct NoOptions {
  void Declare(OptionSet&) {}
  bool IsValid(std::string*) const { return true; }
};

/// Parameterizations by name ("dubins", "dubins-reduced", "linkage", ...), with their options.
class ParameterizationRegistry {
 public:
  struct Entry {
    std::string name;
    std::string description;
    std::function<std::unique_ptr<Parameterization>(const Scenario&, const KeyValues&)> create;
    std::function<std::vector<OptionInfo>()> describe;
  };

  template <class ParamT>
  void Add(const std::string& name, const std::string& description) {
    using Options = typename ParamT::Options;
    entries_.push_back(Entry{
        name, description,
        [name](const Scenario& scenario, const KeyValues& kv) {
          Options options;
          OptionSet set;
          options.Declare(set);
          set.Apply(kv, name);
          if (const std::string error = OptionsError(options); !error.empty())
            throw InputError(name + ": " + error);
          return ParamT::Make(options, scenario);
        },
        [] {
          Options options;
          OptionSet set;
          options.Declare(set);
          return set.Describe();
        }});
  }
  /// Throws InputError for an unknown name (listing the known ones) or a bad option.
  std::unique_ptr<Parameterization> Create(const std::string& name, const Scenario& scenario,
                                           const KeyValues& options = {}) const;
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<std::string> names() const;

 private:
  std::vector<Entry> entries_;
};

}  // namespace sensepath::search

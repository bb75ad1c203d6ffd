#pragma once
// Planners are built by name with key=value options. Each component registers its own planners
// with an explicit function (RegisterDiscretePlanners, ...), so no static-initialisation tricks
// are needed and tests can build a registry holding exactly what they test.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sensepath/core/error.h"
#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"

namespace sensepath {

class PlannerRegistry {
 public:
  struct Entry {
    std::string name;
    std::string description;  ///< one line
    std::function<std::unique_ptr<Planner>(const KeyValues&)> create;
    std::function<std::vector<OptionInfo>()> describe;
    Capabilities capabilities;  ///< what the planner serves (Planner::capabilities())
  };

  /// Registers PlannerT, constructed as PlannerT(name, options, capabilities). PlannerT::Options
  /// must have Declare(OptionSet&) and IsValid(std::string*). `defaults` lets two names share a
  /// class with different presets (lrta / nilrta). `capabilities` declares what the planner
  /// serves beyond open paths with footprint sensors (closed tours, free start, disk sensor,
  /// disk regions); Plan() refuses the rest.
  template <class PlannerT>
  void Add(const std::string& name, const std::string& description,
           typename PlannerT::Options defaults = {}, Capabilities capabilities = {}) {
    using Options = typename PlannerT::Options;
    AddEntry(Entry{
        name, description,
        [name, defaults, capabilities](const KeyValues& kv) -> std::unique_ptr<Planner> {
          Options options = defaults;
          OptionSet set;
          options.Declare(set);
          set.Apply(kv, name);
          if (const std::string error = OptionsError(options); !error.empty())
            throw InputError(name + ": " + error);
          return std::make_unique<PlannerT>(name, options, capabilities);
        },
        [defaults]() {
          Options options = defaults;
          OptionSet set;
          options.Declare(set);
          return set.Describe();
        },
        capabilities});
  }
  /// The same with the class's default options.
  template <class PlannerT>
  void Add(const std::string& name, const std::string& description, Capabilities capabilities) {
    Add<PlannerT>(name, description, typename PlannerT::Options{}, capabilities);
  }

  /// Throws InputError for an unknown name ("unknown planner 'x' (known: ...)") or a bad option
  /// (the message Plan() of a planner built directly with those options gives as kInvalidInput).
  std::unique_ptr<Planner> Create(const std::string& name, const KeyValues& options = {}) const;
  const Entry* Find(const std::string& name) const;
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<std::string> names() const;

 private:
  void AddEntry(Entry entry);
  std::vector<Entry> entries_;
};

}  // namespace sensepath

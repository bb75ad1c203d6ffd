#include "sensepath/search/parameterization.h"

namespace sensepath::search {

std::unique_ptr<Parameterization> ParameterizationRegistry::Create(const std::string& name,
                                                                   const Scenario& scenario,
                                                                   const KeyValues& options) const {
  for (const Entry& e : entries_)
    if (e.name == name) return e.create(scenario, options);
  std::string known;
  for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError("unknown parameterization '" + name + "' (known: " + known + ")");
}

std::vector<std::string> ParameterizationRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

}  // namespace sensepath::search

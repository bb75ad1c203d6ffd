#include "sensepath/core/registry.h"

namespace sensepath {

void PlannerRegistry::AddEntry(Entry entry) {
  if (Find(entry.name)) throw std::logic_error("planner '" + entry.name + "' registered twice");
  entries_.push_back(std::move(entry));
}

const PlannerRegistry::Entry* PlannerRegistry::Find(const std::string& name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> PlannerRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

std::unique_ptr<Planner> PlannerRegistry::Create(const std::string& name,
                                                 const KeyValues& options) const {
  const Entry* e = Find(name);
  if (!e) {
    std::string known;
    for (const Entry& x : entries_) known += (known.empty() ? "" : ", ") + x.name;
    throw InputError("unknown planner '" + name + "' (known: " + known + ")");
  }
  return e->create(options);
}

}  // namespace sensepath

#include "support/dtspn.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sensepath/dubins/dubins_path.h"

namespace sensepath::testing {

namespace {

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> row;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string DtspnDataDir() { return std::string(SENSEPATH_SOURCE_DIR) + "/tests/data/dtspn/instances"; }

std::vector<DtspnTour> ReadDtspnTours() {
  std::map<std::string, DtspnTour> by_name;
  std::vector<std::string> names;
  // reference.csv: name,n,turn_radius,delta,lower_bound,upper_bound,gap_percent,time_s
  for (const auto& r : ReadCsv(DtspnDataDir() + "/reference.csv")) {
    DtspnTour& t = by_name[r.at(0)];
    t.name = r.at(0);
    t.turn_radius = std::stod(r.at(2));
    t.lower_bound = std::stod(r.at(4));
    t.upper_bound = std::stod(r.at(5));
    names.push_back(t.name);
  }
  // upper_bound_tours.csv: name,visit,x,y,heading,leg_length
  for (const auto& r : ReadCsv(DtspnDataDir() + "/upper_bound_tours.csv")) {
    DtspnTour& t = by_name.at(r.at(0));
    if (std::stoi(r.at(1)) != static_cast<int>(t.visits.size()))
      throw std::runtime_error("visits out of order in " + t.name);
    t.visits.push_back({std::stod(r.at(2)), std::stod(r.at(3)), std::stod(r.at(4))});
    t.legs.push_back(std::stod(r.at(5)));
  }
  std::vector<DtspnTour> out;
  for (const auto& n : names) out.push_back(by_name.at(n));
  return out;
}

Scenario DtspnScenario(const DtspnTour& tour) {
  const std::string file = DtspnDataDir() + "/" + tour.name + ".txt";
  return ParseDtspn(Slurp(file), file, tour.turn_radius);
}

PlanResult DtspnTourPlan(const DtspnTour& tour) {
  PlanResult plan;
  plan.planner = "OptimalDTSPN";
  plan.turn_radius = tour.turn_radius;
  plan.path = Path(tour.visits.front(), tour.turn_radius);
  const size_t n = tour.visits.size();
  for (size_t k = 0; k < n; ++k) {
    const Pose& from = tour.visits[k];
    const Pose& to = tour.visits[(k + 1) % n];
    plan.path.Append(dubins::DubinsShortest(from, to, tour.turn_radius).ToPath(from));
  }
  plan.length = plan.path.length();
  return plan;
}

}  // namespace sensepath::testing

#include "sensepath/experiments/report.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>
#include <tuple>
#include <type_traits>

#include "sensepath/core/error.h"

namespace sensepath::experiments {

namespace {

// Statistics with 6 significant digits (times of the potential fields are microseconds);
// steps with a fixed number of decimals.
std::string Fmt(double v) {
  if (std::fabs(v) < 1e-12) v = 0.0;  // no "-0"
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Fixed(double v, int digits) {
  if (std::fabs(v) < 0.5 * std::pow(10.0, -digits)) v = 0.0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? "\"\"" : std::string(1, c);
  return q + "\"";
}

std::string LatexField(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '%' || c == '&' || c == '#' || c == '$') out += '\\';
    out += c;
  }
  return out;
}

// Steps are compared after rounding, so 0.177 from a config and 0.17700000001 group together.
long long StepKey(double step) { return std::llround(step * 1e9); }

}  // namespace

namespace {

// Rows of one table with every column `each` lists, as csv (a header line) or json (one object
// per line, numbers as numbers; NaN (no bound) and infinity (no upper bound) empty or null).
template <class Row, class Each>
std::string RenderColumns(const std::vector<Row>& rows, const std::string& format,
                          const std::string& flag, Each each) {
  if (format != "csv" && format != "json")
    throw InputError("--format: expected csv or json with " + flag + ", got '" + format + "'");
  std::ostringstream out;
  if (format == "csv") {
    Table t;
    each(rows.empty() ? Row{} : rows.front(),
         [&](const char* name, const auto&) { t.header.push_back(name); });
    for (const Row& r : rows) {
      t.rows.emplace_back();
      each(r, [&](const char*, const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) t.rows.back().push_back(v);
        else if constexpr (std::is_floating_point_v<T>)
          t.rows.back().push_back(std::isfinite(v) ? nlohmann::json(v).dump() : "");
        else t.rows.back().push_back(std::to_string(static_cast<int64_t>(v)));
      });
    }
    return RenderTable(t, "csv");
  }
  for (const Row& r : rows) {
    nlohmann::json j = nlohmann::json::object();
    each(r, [&](const char* name, const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, bool>) j[name] = v ? 1 : 0;
      else j[name] = v;
    });
    out << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  }
  return out.str();
}

}  // namespace

std::string RenderRuns(const std::vector<RunRow>& rows, const std::string& format) {
  return RenderColumns(rows, format, "--runs",
                       [](const RunRow& r, auto&& f) { ForEachReadColumn(r, f); });
}

std::string RenderBounds(const std::vector<BoundRow>& rows, const std::string& format) {
  return RenderColumns(rows, format, "--bounds",
                       [](const BoundRow& r, auto&& f) { ForEachBoundColumn(r, f); });
}

std::string RenderProgress(const std::vector<ProgressRow>& rows, const std::string& format) {
  return RenderColumns(rows, format, "--progress",
                       [](const ProgressRow& r, auto&& f) { ForEachProgressColumn(r, f); });
}

std::string RenderTable(const Table& t, const std::string& format) {
  std::ostringstream out;
  if (format == "csv") {
    for (size_t i = 0; i < t.header.size(); ++i) out << (i ? "," : "") << CsvField(t.header[i]);
    out << "\n";
    for (const auto& row : t.rows) {
      for (size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << CsvField(row[i]);
      out << "\n";
    }
  } else if (format == "md") {
    out << "|";
    for (const auto& h : t.header) out << " " << h << " |";
    out << "\n|";
    for (size_t i = 0; i < t.header.size(); ++i) out << (i < 1 ? "---|" : "---:|");
    out << "\n";
    for (const auto& row : t.rows) {
      out << "|";
      for (const auto& c : row) out << " " << c << " |";
      out << "\n";
    }
  } else if (format == "latex") {
    out << "\\begin{tabular}{l" << std::string(t.header.size() > 0 ? t.header.size() - 1 : 0, 'r')
        << "}\n\\hline\n";
    for (size_t i = 0; i < t.header.size(); ++i)
      out << (i ? " & " : "") << LatexField(t.header[i]);
    out << " \\\\\n\\hline\n";
    for (const auto& row : t.rows) {
      for (size_t i = 0; i < row.size(); ++i) out << (i ? " & " : "") << LatexField(row[i]);
      out << " \\\\\n";
    }
    out << "\\hline\n\\end{tabular}\n";
  } else {
    throw InputError("--format: expected md, csv or latex, got '" + format + "'");
  }
  return out.str();
}

void CheckMetric(const std::string& metric) {
  static const char* kMetrics[] = {"length_rt",      "length",         "wall_s",
                                   "time_to_best_s", "nodes_expanded", "peak_nodes",
                                   "evaluations",    "iterations",     "gap"};
  for (const char* m : kMetrics)
    if (metric == m) return;
  throw InputError("--metric: unknown metric '" + metric +
                   "' (known: length_rt, length, wall_s, time_to_best_s, nodes_expanded, "
                   "peak_nodes, evaluations, iterations, gap)");
}

double MetricValue(const RunRow& r, const std::string& metric) {
  if (metric == "length_rt") return r.length_rt;
  if (metric == "length") return r.length;
  if (metric == "wall_s") return r.wall_s;
  if (metric == "time_to_best_s") return r.time_to_best_s;
  if (metric == "nodes_expanded") return static_cast<double>(r.nodes_expanded);
  if (metric == "peak_nodes") return static_cast<double>(r.peak_nodes);
  if (metric == "evaluations") return static_cast<double>(r.evaluations);
  if (metric == "iterations") return static_cast<double>(r.iterations);
  if (metric == "gap") return r.gap;
  CheckMetric(metric);
  return 0.0;
}

std::vector<GroupStats> GroupSummaries(const std::vector<RunRow>& rows, const std::string& metric) {
  CheckMetric(metric);
  std::map<std::string, int> label_order;
  for (const RunRow& r : rows) label_order.emplace(r.label, static_cast<int>(label_order.size()));
  using Key = std::tuple<int, long long, int>;
  std::map<Key, GroupStats> groups;
  std::map<Key, std::vector<double>> values;
  for (const RunRow& r : rows) {
    const Key k{label_order[r.label], StepKey(r.step_rad), r.targets};
    GroupStats& g = groups[k];
    g.label = r.label;
    g.step_rad = r.step_rad;
    g.targets = r.targets;
    ++g.runs;
    if (r.status != "ok") ++g.not_ok;
    if (!r.senses_all) {
      ++g.unsensed;
      continue;
    }
    const double v = MetricValue(r, metric);
    if (std::isnan(v)) ++g.no_value;  // a gap with no bound of the scenario stored
    else values[k].push_back(v);
  }
  std::vector<GroupStats> out;
  for (auto& [k, g] : groups) {
    g.stats = Summarize(values[k]);
    out.push_back(g);
  }
  return out;
}

Table SummaryTable(const std::vector<GroupStats>& groups, const std::string& metric) {
  Table t;
  if (metric == "gap") {  // an excess over a certified bound: its quantiles, and runs unbounded
    t.header = {"planner", "step_rad", "targets", "runs", "not_ok", "unsensed", "no_bound",
                "mean_gap", "median_gap", "p95_gap", "max_gap"};
    for (const GroupStats& g : groups) {
      auto stat = [&](double v) { return g.stats.n > 0 ? Fmt(v) : std::string("-"); };  // no bound
      t.rows.push_back({g.label, Fixed(g.step_rad, 3), std::to_string(g.targets),
                        std::to_string(g.runs), std::to_string(g.not_ok),
                        std::to_string(g.unsensed), std::to_string(g.no_value),
                        stat(g.stats.mean), stat(g.stats.median), stat(g.stats.p95),
                        stat(g.stats.max)});
    }
    return t;
  }
  t.header = {"planner", "step_rad", "targets", "runs", "not_ok", "unsensed",
              "mean_" + metric, "std", "bound_99.7", "min", "max"};
  for (const GroupStats& g : groups)
    t.rows.push_back({g.label, Fixed(g.step_rad, 3), std::to_string(g.targets),
                      std::to_string(g.runs), std::to_string(g.not_ok), std::to_string(g.unsensed),
                      Fmt(g.stats.mean), Fmt(g.stats.stddev), Fmt(g.stats.bound), Fmt(g.stats.min),
                      Fmt(g.stats.max)});
  return t;
}

std::vector<PairedGroup> PairedSummaries(const std::vector<RunRow>& rows, const std::string& a,
                                         const std::string& b, const std::string& metric) {
  CheckMetric(metric);
  // Pair by (scenario hash, step, seed) within each (step, targets) group.
  using Pair = std::tuple<long long, int, std::string, int64_t>;
  std::map<Pair, double> va, vb;
  bool seen_a = false, seen_b = false;
  for (const RunRow& r : rows) {
    if (!r.senses_all || std::isnan(MetricValue(r, metric))) continue;
    const Pair k{StepKey(r.step_rad), r.targets, r.scenario_hash, r.seed};
    if (r.label == a) va[k] = MetricValue(r, metric), seen_a = true;
    if (r.label == b) vb[k] = MetricValue(r, metric), seen_b = true;
  }
  if (!seen_a) throw InputError("--paired: no usable runs of planner '" + a + "' in the database");
  if (!seen_b) throw InputError("--paired: no usable runs of planner '" + b + "' in the database");
  std::map<std::pair<long long, int>, std::pair<std::vector<double>, std::vector<double>>> groups;
  std::map<std::pair<long long, int>, double> steps;
  for (const auto& [k, x] : va) {
    auto it = vb.find(k);
    if (it == vb.end()) continue;
    const std::pair<long long, int> g{std::get<0>(k), std::get<1>(k)};
    groups[g].first.push_back(x);
    groups[g].second.push_back(it->second);
    steps[g] = std::get<0>(k) * 1e-9;
  }
  std::vector<PairedGroup> out;
  for (const auto& [g, ab] : groups) {
    PairedGroup p;
    p.a = a;
    p.b = b;
    p.step_rad = steps[g];
    p.targets = g.second;
    p.stats = SummarizePaired(ab.first, ab.second);
    out.push_back(p);
  }
  return out;
}

Table PairedTable(const std::vector<PairedGroup>& groups, const std::string& metric) {
  Table t;
  t.header = {"difference", "step_rad", "targets", "pairs", "mean_d_" + metric, "std",
              "mean+3sd", "bound_99.7"};
  for (const PairedGroup& g : groups)
    t.rows.push_back({g.a + " - " + g.b, Fixed(g.step_rad, 3), std::to_string(g.targets),
                      std::to_string(g.stats.n), Fmt(g.stats.mean), Fmt(g.stats.stddev),
                      Fmt(g.stats.mean_plus_3sd), Fmt(g.stats.bound)});
  return t;
}

Table PdfTable(const std::vector<RunRow>& rows, const std::string& label, const std::string& metric,
               double step_rad, int targets) {
  CheckMetric(metric);
  double step = step_rad;
  int count = targets;
  for (const RunRow& r : rows) {
    if (r.label != label || !r.senses_all) continue;
    if (step_rad <= 0 && (step <= 0 || r.step_rad < step)) step = r.step_rad;
    if (targets <= 0 && (count <= 0 || r.targets < count)) count = r.targets;
  }
  std::vector<double> x;
  for (const RunRow& r : rows)
    if (r.label == label && r.senses_all && StepKey(r.step_rad) == StepKey(step) &&
        r.targets == count && !std::isnan(MetricValue(r, metric)))
      x.push_back(MetricValue(r, metric));
  if (x.empty())
    throw InputError("--pdf: no usable runs of '" + label + "' at that step and target count");
  const ZPdf pdf = ZScorePdf(x);
  Table t;
  t.header = {"z", "density", "cumulative", metric};
  double cum = 0.0;
  for (size_t i = 0; i < pdf.z.size(); ++i) {
    cum += pdf.density[i] * pdf.dz;
    t.rows.push_back({Fmt(pdf.z[i]), Fmt(pdf.density[i]), Fmt(cum),
                      Fmt(pdf.mean + pdf.z[i] * pdf.stddev)});
  }
  return t;
}

std::vector<FitReport> FitReports(const std::vector<RunRow>& rows, const std::string& metric,
                                  double min_step, double max_step) {
  std::vector<FitReport> out;
  const double tol = 1e-3;
  std::map<std::pair<std::string, int>, std::vector<const GroupStats*>> by_label;
  const std::vector<GroupStats> groups = GroupSummaries(rows, metric);
  std::vector<std::pair<std::string, int>> order;
  for (const GroupStats& g : groups) {
    if (g.step_rad < min_step - tol || g.step_rad > max_step + tol || g.stats.n == 0) continue;
    const auto key = std::make_pair(g.label, g.targets);
    if (!by_label.count(key)) order.push_back(key);
    by_label[key].push_back(&g);
  }
  for (const auto& key : order) {
    const auto& gs = by_label[key];
    if (gs.size() < 2) continue;
    std::vector<double> x, y;
    FitReport f;
    f.label = key.first;
    f.targets = key.second;
    f.min_step = gs.front()->step_rad;
    f.mean_at_min_step = gs.front()->stats.mean;
    for (const GroupStats* g : gs) {
      x.push_back(g->step_rad);
      y.push_back(g->stats.mean);
      if (g->step_rad < f.min_step) {
        f.min_step = g->step_rad;
        f.mean_at_min_step = g->stats.mean;
      }
    }
    f.steps = static_cast<int>(x.size());
    f.fit = FitZeroSlopeQuadratic(x, y);
    // §4.2.1: "the average path length at a step size of 0.177 radians is only 1.8 % longer
    // than the predicted average path length at a step size of zero radians".
    f.gap_percent = f.fit.b != 0.0 ? (f.mean_at_min_step - f.fit.b) / f.fit.b * 100.0 : 0.0;
    out.push_back(f);
  }
  return out;
}

Table FitTable(const std::vector<FitReport>& fits) {
  Table t;
  t.header = {"planner", "targets", "steps", "a", "b (zero step)", "min_step", "mean_at_min_step",
              "gap_%", "rms"};
  for (const FitReport& f : fits)
    t.rows.push_back({f.label, std::to_string(f.targets), std::to_string(f.steps), Fmt(f.fit.a),
                      Fmt(f.fit.b), Fixed(f.min_step, 3), Fmt(f.mean_at_min_step), Fixed(f.gap_percent, 3),
                      Fmt(f.fit.rms)});
  return t;
}

}  // namespace sensepath::experiments

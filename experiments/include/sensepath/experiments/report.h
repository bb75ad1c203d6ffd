#pragma once
// `sensepath report`: the §4.1.2 statistics of a results database, grouped by planner label x
// step x target count, paired differences between two planners on the same runs, and the
// §4.2.1 zero-step fit; rendered as Markdown, CSV or LaTeX tables.

#include <string>
#include <vector>

#include "sensepath/experiments/results_db.h"
#include "sensepath/experiments/stats.h"

namespace sensepath::experiments {

/// Plain table, rendered by RenderTable.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
/// `format` is md, csv or latex; throws InputError naming --format otherwise.
std::string RenderTable(const Table& table, const std::string& format);

/// Rows with every column (results_db.h ForEachColumn), `format` csv (a header line) or json
/// (one object per line, numbers as numbers).
std::string RenderRuns(const std::vector<RunRow>& rows, const std::string& format);
/// The tables `bounds` and `progress` (results_db.h) the same way.
std::string RenderBounds(const std::vector<BoundRow>& rows, const std::string& format);
std::string RenderProgress(const std::vector<ProgressRow>& rows, const std::string& format);

/// The value a metric takes in a row: length_rt, length, wall_s, time_to_best_s,
/// nodes_expanded, peak_nodes, evaluations, iterations or gap (NaN when no bound of the run's
/// scenario is stored; such runs are left out of every statistic). Throws InputError naming
/// --metric.
double MetricValue(const RunRow& row, const std::string& metric);
void CheckMetric(const std::string& metric);

struct GroupStats {
  std::string label;
  double step_rad = 0.0;
  int targets = 0;
  int64_t runs = 0;      ///< every run of the group
  int64_t not_ok = 0;    ///< stopped by a limit or failed (thesis §4.1.1: noted, still used)
  int64_t unsensed = 0;  ///< results that do not sense every target: left out of the stats
  int64_t no_value = 0;  ///< runs sensing every target without a value (gap: no bound stored)
  Summary stats;         ///< over the runs that sense every target and have a value
};
/// Groups in order of label (first appearance), step, target count.
std::vector<GroupStats> GroupSummaries(const std::vector<RunRow>& rows, const std::string& metric);
/// One row per group: mean, sigma, the 99.7 % bound, min and max; for `gap` mean, median, 95th
/// percentile and max, with the runs that had no bound (`no_bound`).
Table SummaryTable(const std::vector<GroupStats>& groups, const std::string& metric);

struct PairedGroup {
  std::string a, b;
  double step_rad = 0.0;
  int targets = 0;
  PairedSummary stats;  ///< of a - b over runs of both on the same scenario, step and seed
};
std::vector<PairedGroup> PairedSummaries(const std::vector<RunRow>& rows, const std::string& a,
                                         const std::string& b, const std::string& metric);
Table PairedTable(const std::vector<PairedGroup>& groups, const std::string& metric);

/// The §4.1.2 pdf of one group (label, step, targets) as a table: z, density P_i, cumulative
/// sum of P_i dz and the value in data units, one row per bin; then the bound. step <= 0 or
/// targets <= 0 pick the group's smallest. Throws InputError naming --pdf if there is no data.
Table PdfTable(const std::vector<RunRow>& rows, const std::string& label, const std::string& metric,
               double step_rad, int targets);

/// §4.2.1, Fig. 4.7: f(x) = a x^2 + b fitted to the mean of `metric` over the steps in
/// [min_step, max_step], per label and target count.
struct FitReport {
  std::string label;
  int targets = 0;
  int steps = 0;
  QuadraticFit fit;
  double min_step = 0.0;
  double mean_at_min_step = 0.0;
  double gap_percent = 0.0;  ///< (mean at the smallest step - b) / b, in %
};
std::vector<FitReport> FitReports(const std::vector<RunRow>& rows, const std::string& metric,
                                  double min_step = 0.177, double max_step = 0.412);
Table FitTable(const std::vector<FitReport>& fits);

}  // namespace sensepath::experiments

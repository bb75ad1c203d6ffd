// `sensepath report`: the §4.1.2 statistics of a results database.
#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/report.h"

namespace sensepath::cli {

Command AddReportCommand(CLI::App& parent) {
  struct Args {
    std::string db, format = "md", metric = "length_rt", paired, pdf;
    double pdf_step = 0.0;
    int pdf_targets = 0;
    bool fit = false, runs = false, bounds = false, progress = false;
    double fit_min = 0.177, fit_max = 0.412;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "report",
      "Statistics of a results database (thesis §4.1.2): mean, standard deviation and the 99.7 % "
      "one-sided bound from the 5,000-bin z-score pdf, by planner x step x target count");
  app->add_option("--db", a->db, "Results database")->required();
  app->add_option("--format", a->format,
                  "md, csv or latex; with --runs, --bounds or --progress: csv or json (JSON Lines)")
      ->capture_default_str();
  app->add_flag("--runs", a->runs,
                "Print the runs the statistics count (the latest of each label, scenario, step "
                "and seed), every column, instead of a table");
  app->add_flag("--bounds", a->bounds,
                "Print the table bounds (one certified lower bound per scenario and bound "
                "setting), every column, instead of a table; csv or json");
  app->add_flag("--progress", a->progress,
                "Print the table progress (each bound's lower and upper bound against time), "
                "every column, instead of a table; csv or json");
  app->add_option("--metric", a->metric,
                  "length_rt, length, wall_s, time_to_best_s, nodes_expanded, peak_nodes, "
                  "evaluations, iterations, gap (length / the scenario's certified lower bound "
                  "- 1: mean, median, 95th percentile; needs a config with bound:)")
      ->capture_default_str();
  app->add_option("--paired", a->paired,
                  "A,B: statistics of A - B on the same scenarios (mean + 3 sigma, §4.2.1)");
  app->add_flag("--fit", a->fit,
                "Fit f(x) = a x^2 + b to the mean over steps (§4.2.1, Fig. 4.7): b and the gap at "
                "the smallest step, %");
  app->add_option("--pdf", a->pdf,
                  "LABEL: print the 5,000-bin z-score pdf of one group (z, density, cumulative; "
                  "§4.1.2) instead of the table");
  app->add_option("--pdf-step", a->pdf_step, "--pdf group's step, rad (default: the smallest)");
  app->add_option("--pdf-targets", a->pdf_targets, "--pdf group's target count (default: the smallest)");
  app->add_option("--fit-min", a->fit_min, "Smallest step of the fit, rad")->capture_default_str();
  app->add_option("--fit-max", a->fit_max, "Largest step of the fit, rad")->capture_default_str();
  return {app, [a]() -> int {
            if (a->runs + a->bounds + a->progress > 1)
              throw InputError("--runs, --bounds, --progress: give one of them");
            const bool rows_out = a->runs || a->bounds || a->progress;
            const std::string flag = a->runs ? "--runs" : a->bounds ? "--bounds" : "--progress";
            if (rows_out ? a->format != "csv" && a->format != "json"
                         : a->format != "md" && a->format != "csv" && a->format != "latex")
              throw InputError("--format: expected " +
                               (rows_out ? "csv or json with " + flag : std::string("md, csv or latex")) +
                               ", got '" + a->format + "'");
            experiments::CheckMetric(a->metric);
            // Read-only: a report never writes to (or creates anything in) the file.
            const experiments::ResultsDb db(a->db, experiments::ResultsDb::Mode::kReadOnly);
            if (a->bounds || a->progress) {
              std::cout << (a->bounds ? experiments::RenderBounds(db.Bounds(), a->format)
                                      : experiments::RenderProgress(db.Progress(), a->format));
              return 0;
            }
            int64_t superseded = 0;
            const auto all = db.Rows();
            if (all.empty()) {
              std::cerr << "sensepath: report: '" << a->db << "' holds no runs\n";
              return 0;
            }
            const auto rows = experiments::LatestRuns(all, &superseded);
            if (superseded > 0)
              std::cerr << "sensepath: report: " << superseded
                        << " runs left out, superseded by a later run of the same label, scenario, "
                           "step and seed\n";
            if (a->metric == "gap" && db.BoundCount() == 0)
              std::cerr << "sensepath: report: '" << a->db
                        << "' holds no lower bounds, so no gaps (run a config with bound:)\n";
            if (a->runs) {
              std::cout << experiments::RenderRuns(rows, a->format);
              return 0;
            }
            experiments::Table table;
            if (!a->pdf.empty()) {
              table = experiments::PdfTable(rows, a->pdf, a->metric, a->pdf_step, a->pdf_targets);
            } else if (!a->paired.empty()) {
              const size_t comma = a->paired.find(',');
              if (comma == std::string::npos || comma == 0 || comma + 1 == a->paired.size())
                throw InputError("--paired: expected A,B (two planner labels)");
              table = experiments::PairedTable(
                  experiments::PairedSummaries(rows, a->paired.substr(0, comma),
                                               a->paired.substr(comma + 1), a->metric),
                  a->metric);
            } else if (a->fit) {
              if (!(a->fit_min > 0) || !(a->fit_max > a->fit_min))
                throw InputError("--fit-min/--fit-max: need 0 < min < max");
              table = experiments::FitTable(
                  experiments::FitReports(rows, a->metric, a->fit_min, a->fit_max));
            } else {
              table = experiments::SummaryTable(experiments::GroupSummaries(rows, a->metric),
                                                a->metric);
            }
            std::cout << experiments::RenderTable(table, a->format);
            return 0;
          }};
}

}  // namespace sensepath::cli

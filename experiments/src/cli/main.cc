// sensepath: the command line. Every verb has --help; errors are one line on stderr.
#include <iostream>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/results_db.h"

int main(int argc, char** argv) {
  using sensepath::Printable;  // every message quotes input bytes escaped
  CLI::App app{
      "sensepath: plans the shortest flyable path along which an aircraft's sensor footprint "
      "passes over every one of a group of closely spaced, known targets (Howlett 2003)."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every verb");
  app.set_version_flag("--version", "sensepath " + sensepath::experiments::CodeVersion(),
                       "Print the code version (git describe at build time) and exit");
  std::vector<sensepath::cli::Command> commands = {
      sensepath::cli::AddDemoCommand(app),
      sensepath::cli::AddDubinsCommand(app),
      sensepath::cli::AddDtspnBenchCommand(app),
      sensepath::cli::AddLandscapeCommand(app),
      sensepath::cli::AddPlanCommand(app),
      sensepath::cli::AddPlannersCommand(app),
      sensepath::cli::AddVerifyCommand(app),
      sensepath::cli::AddGenerateCommand(app),
      sensepath::cli::AddExperimentCommand(app),
      sensepath::cli::AddMergeCommand(app),
      sensepath::cli::AddReportCommand(app),
  };
  if (argc > 1 && argv[1][0] != '-') {
    const std::string verb = argv[1];
    bool known = false;
    std::string all;
    for (const auto& c : commands) {
      known = known || c.app->get_name() == verb;
      all += (all.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!known) {
      std::cerr << "sensepath: error: unknown verb '" << Printable(verb) << "' (known: " << all
                << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "sensepath: error: " << Printable(e.what()) << "\n";
    return 2;
  }
  try {
    for (const auto& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const sensepath::InputError& e) {
    std::cerr << "sensepath: error: " << Printable(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sensepath: internal error: " << Printable(e.what()) << "\n";
    return 3;
  }
  return 0;
}

#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/experiments/builtin.h"

namespace sensepath::cli {

Command AddPlannersCommand(CLI::App& parent) {
  auto json = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand("planners", "List planners, their options and defaults");
  app->add_flag("--json", *json, "Print as JSON");
  return {app, [json]() -> int {
            const auto registry = experiments::BuiltinRegistry();
            if (*json) {
              nlohmann::json out = nlohmann::json::array();
              for (const auto& e : registry.entries()) {
                nlohmann::json opts = nlohmann::json::array();
                for (const auto& o : e.describe())
                  opts.push_back({{"key", o.key}, {"type", o.type}, {"default", o.default_value},
                                  {"help", o.help}, {"range", o.range}});
                out.push_back({{"name", e.name}, {"description", e.description},
                               {"capabilities", e.capabilities.ToJson()}, {"options", opts}});
              }
              std::cout << out.dump(2) << "\n";
              return 0;
            }
            for (const auto& e : registry.entries()) {
              std::cout << e.name << "\n    " << e.description << "\n    serves: "
                        << e.capabilities.ToString() << "\n";
              for (const auto& o : e.describe())
                std::cout << "    " << std::left << std::setw(28) << (o.key + "=" + o.default_value)
                          << " " << o.help << "\n";
            }
            return 0;
          }};
}

}  // namespace sensepath::cli

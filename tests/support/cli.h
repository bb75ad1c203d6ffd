#pragma once
// Fixture of the end-to-end tests: runs the `sensepath` executable in a fresh folder per test and
// captures its exit status, stdout and stderr.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace sensepath::testing {

struct CliRun {
  int code = 0;
  std::string out, err;
};

std::string Slurp(const std::filesystem::path& p);

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  std::filesystem::path Write(const std::string& name, const std::string& text);
  /// Runs `sensepath ARGS` in dir_ with `input` on stdin (120 s cap).
  CliRun Sensepath(const std::string& args, const std::string& input = "");
  /// Bad input: exit status 2, exactly one line on stderr, naming `what`.
  void ExpectOneLineError(const CliRun& r, const std::string& what, const std::string& context = "");
  void ExpectOneLineError(const std::string& args, const std::string& what) {
    ExpectOneLineError(Sensepath(args), what, args);
  }

  std::filesystem::path dir_;
  std::string bin_;     ///< absolute path of the executable ($SENSEPATH_BIN)
  std::string source_;  ///< the source tree ($SENSEPATH_SOURCE)
};

}  // namespace sensepath::testing

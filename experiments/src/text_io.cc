#include "sensepath/experiments/text_io.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sensepath/core/error.h"

namespace sensepath::experiments {

void RequireReadableFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(what + ": '" + path + "' is a directory");
  if (!std::ifstream(path, std::ios::binary)) throw InputError(what + ": cannot read '" + path + "'");
}

std::string ReadTextFile(const std::string& path, const std::string& what) {
  RequireReadableFile(path, what);
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(what + ": cannot read '" + path + "'");
  return s.str();
}

}  // namespace sensepath::experiments

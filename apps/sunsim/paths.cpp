// paths.cpp — where sunsim finds its coefficient tables, and `-` for a config read from stdin.
//
// The data folder (igrf13coeffs.txt, igrf14coeffs.txt), first match wins:
//   1. the environment variable SUNSIM_DATA_DIR, when set and not empty (taken as given, even without tables:
//      an explicit choice is never second-guessed; a missing table is then reported with its path);
//   2. <folder of the executable>/SUNSIM_DATA_REL, i.e. <prefix>/share/sunsim beside <prefix>/bin/sunsim (an
//      installed copy, relocatable: the prefix may be moved), when it holds igrf13coeffs.txt;
//   3. SUNSIM_BUILD_DATA_DIR, the source tree's data/ (a binary run from its build folder), when it holds it;
//   4. otherwise the folder of rule 2, so that the error names where the installed tables were expected.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/error.hpp"
#include "commands.hpp"

#ifndef SUNSIM_DATA_REL
#define SUNSIM_DATA_REL "../share/sunsim"
#endif
#ifndef SUNSIM_BUILD_DATA_DIR
#define SUNSIM_BUILD_DATA_DIR "data"
#endif

namespace sunsim {
namespace {

bool has_tables(const std::string& dir) { return ::access((dir + "/igrf13coeffs.txt").c_str(), R_OK) == 0; }

/// The folder holding the running executable (Linux: /proc/self/exe), empty when unknown.
std::string executable_dir() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return "";
  const std::string exe(buf.data(), static_cast<std::size_t>(n));
  const auto slash = exe.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : exe.substr(0, slash);
}

}  // namespace

DataDir find_data_dir() {
  if (const char* env = std::getenv("SUNSIM_DATA_DIR"); env && *env) return {env, "environment SUNSIM_DATA_DIR"};
  const std::string exe_dir = executable_dir();
  const std::string installed =
      exe_dir.empty() ? std::string() : (std::filesystem::path(exe_dir) / SUNSIM_DATA_REL).lexically_normal().string();
  if (!installed.empty() && has_tables(installed)) return {installed, "installed, beside the executable"};
  if (has_tables(SUNSIM_BUILD_DATA_DIR)) return {SUNSIM_BUILD_DATA_DIR, "source tree"};
  return {installed.empty() ? std::string(SUNSIM_BUILD_DATA_DIR) : installed, "not found"};
}

CLI::Validator config_file_or_stdin() {
  return CLI::Validator(
      [](std::string& path) { return path == "-" ? std::string() : CLI::ExistingFile(path); }, "FILE|-",
      "ExistingFileOrStdin");
}

adcs::RunConfig load_config_arg(const std::string& path, const std::vector<std::string>& overrides,
                                const std::string& data_dir) {
  if (path != "-") return adcs::load_run_config(path, overrides, data_dir);
  std::string text(std::istreambuf_iterator<char>(std::cin), {});
  if (std::cin.bad()) throw adcs::DataError("cannot read the config from standard input");
  return adcs::parse_run_config(text, "<stdin>", overrides, data_dir);
}

}  // namespace sunsim

// error.hpp — the typed errors the library throws. Only apps/sunsim catches them: one clear line on
// stderr and an exit code per class (see apps/sunsim/main.cpp and the README).
#pragma once
#include <stdexcept>
#include <string>

namespace adcs {
/// Bad run configuration or bad argument to a public entry point: names the field, the value, the allowed range.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Bad or missing data file (coefficient table, stdin of a calculator): names the file and line.
struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Integrator failure, NaN, drift beyond a bound: names the simulated time and the reason.
struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Output cannot be written (missing folder, permissions, disk full).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
}  // namespace adcs

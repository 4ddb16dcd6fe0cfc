// fuzz_config.cpp — libFuzzer harness of the run-config gate (adcs::parse_run_config, config.hpp).
//
// Input: the config text; the bytes after the first NUL, if any, are `--set` overrides separated by NULs (so the
// override parser is fuzzed too). Contract checked:
//   * the gate either accepts or throws adcs::ConfigError: any other exception escapes, and libFuzzer reports it
//     as a crash (as it does a sanitizer report, a hang or a stack overflow);
//   * what it accepts, the library accepts: the validators and constructors the run calls do not throw;
//   * the resolved config (what --print-config prints) loads again, to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "adcs/config.hpp"
#include "adcs/dynamics.hpp"
#include "adcs/error.hpp"
#include "adcs/orbit.hpp"
#include "adcs/time.hpp"

namespace {
[[noreturn]] void bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_config: %s: %s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = in.find('\0');
  const std::string text = in.substr(0, nul);
  std::vector<std::string> sets;
  for (std::size_t pos = nul; pos != std::string::npos && pos < in.size();) {
    const std::size_t next = in.find('\0', pos + 1);
    sets.push_back(in.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1));
    pos = next;
  }
  adcs::RunConfig rc;
  try {
    rc = adcs::parse_run_config(text, "fuzz.json", sets, "data");
  } catch (const adcs::ConfigError&) {
    return 0;  // refused: the expected answer to most inputs
  }
  const adcs::Scenario& sc = rc.scenario;
  try {
    sc.wheels.validate();
    sc.mtq.validate();
    sc.controller.validate();
    sc.integrator.validate();
    const adcs::BodyParams body(sc.J_b, sc.wheels.J_rw);
    const adcs::TwoBodyOrbit orbit(sc.orbit);
    (void)orbit.at(0.0);
    (void)adcs::utc_to_jd(sc.epoch_utc);
  } catch (const adcs::ConfigError& e) {
    bug("accepted by the gate, refused by the library", e.what());
  }
  try {
    const adcs::RunConfig again = adcs::parse_run_config(rc.resolved_json, "resolved.json", {}, "data");
    if (again.resolved_json != rc.resolved_json)
      bug("the resolved config does not resolve to itself", rc.resolved_json);
  } catch (const adcs::ConfigError& e) {
    bug("the resolved config is refused", std::string(e.what()) + "\n" + rc.resolved_json);
  }
  return 0;
}

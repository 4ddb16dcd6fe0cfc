// fuzz_igrf.cpp — libFuzzer harness of the IGRF coefficient-table reader (adcs::IgrfModel::parse, igrf.hpp).
//
// Input: the table text. Contract checked:
//   * the reader either returns a model or throws adcs::DataError: any other exception escapes, and libFuzzer
//     reports it as a crash (as it does a sanitizer report, a hang or a stack overflow);
//   * a model it returns keeps the class invariants (igrf.hpp): epochs strictly increasing, 1 <= max_degree <=
//     degree_capacity, a date range first_epoch <= last_epoch < sv_end < max_date;
//   * the synthesis runs on it at the ends and the middle of its range (main field and SV, geodetic and
//     geocentric, a pole) and the simulation's hot path field_ned_nT, without a throw for these valid inputs.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "adcs/error.hpp"
#include "adcs/igrf.hpp"

namespace {
[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "fuzz_igrf: %s\n", what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const adcs::IgrfModel m = adcs::IgrfModel::parse(text, "fuzz.txt");
    const auto& ep = m.epochs();
    if (ep.empty() || ep.size() > std::size_t(adcs::IgrfModel::max_epochs)) bug("epoch count out of range");
    for (std::size_t i = 1; i < ep.size(); ++i)
      if (!(ep[i] > ep[i - 1])) bug("epochs not strictly increasing");
    if (m.max_degree() < 1 || m.max_degree() > adcs::IgrfModel::degree_capacity) bug("max_degree out of range");
    if (!(m.first_epoch() <= m.last_epoch() && m.last_epoch() < m.sv_end() && m.sv_end() < m.max_date()))
      bug("inconsistent date range");
    const double dates[] = {m.first_epoch(), 0.5 * (m.first_epoch() + m.last_epoch()), m.last_epoch(),
                            m.sv_end(), m.max_date()};
    for (const double d : dates) {
      const int deg = m.degree_at(d);
      if (deg < 0 || deg > m.max_degree()) bug("degree_at out of range");
      for (const bool sv : {false, true}) {
        (void)m.synth(sv, d, 1, 500.0, 45.0, 10.0);
        (void)m.synth(sv, d, 1, 0.0, 0.0, 0.0);      // north pole
        (void)m.synth(sv, d, 2, 6871.2, 180.0, -170.0);  // south pole, geocentric
      }
      (void)m.field_ned_nT(d, adcs::Geodetic{0.5, -2.0, 500e3});
    }
  } catch (const adcs::DataError&) {
    return 0;  // refused
  } catch (const adcs::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    bug("synth refused a valid input of a model the reader accepted");
  }
  return 0;
}

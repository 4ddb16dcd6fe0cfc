// bench_format.cpp — speed of the CSV's number text: write_shortest (shortest_double.hpp) against
// std::to_chars, which writes the same characters (tests/test_shortest_double.cpp).
//
// Three sets of 10^6 doubles, of the kinds a run's CSV holds: uniform in [-1e5, 1e5] (angles, rates in RPM,
// field in nT), log-uniform magnitudes 1e-12..1e7 of both signs (torques, positions, dipoles), and the time
// column's tenths of a second over a day. Each is formatted 5 times by each function; the medians in ns per
// number are printed, then one machine-readable line `BENCH format_ns_ours=... format_ns_std=... ratio=...`
// (the log-uniform set, the CSV's commonest kind).
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "adcs/shortest_double.hpp"

namespace {

template <class F>
double median_ns(const std::vector<double>& v, F&& f, std::size_t& sink) {
  std::vector<double> ns;
  char buf[64];
  for (int r = 0; r < 5; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (double x : v) sink += static_cast<std::size_t>(f(buf, x) - buf);
    const auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(v.size()));
  }
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

}  // namespace

int main() {
  std::mt19937_64 rng(1);
  const std::size_t n = 1000000;
  std::vector<double> uniform(n), loguniform(n), times(n);
  std::uniform_real_distribution<double> u(-1e5, 1e5), l(-12, 7);
  for (std::size_t i = 0; i < n; ++i) {
    uniform[i] = u(rng);
    loguniform[i] = std::pow(10.0, l(rng)) * ((rng() & 1) ? 1 : -1);
    times[i] = static_cast<double>(i % 864000) * 0.1;
  }
  const auto ours = [](char* b, double x) { return adcs::write_shortest(b, x); };
  const auto lib = [](char* b, double x) { return std::to_chars(b, b + 64, x).ptr; };
  std::size_t sink = 0;
  std::printf("%-34s %12s %14s %8s\n", "set (10^6 doubles)", "ours ns/num", "to_chars ns/num", "ratio");
  double last_ours = 0, last_lib = 0;
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"uniform [-1e5, 1e5]", &uniform},
                                {"time column (0.1-s steps)", &times},
                                {"log-uniform 1e-12..1e7", &loguniform}}) {
    last_ours = median_ns(*v, ours, sink);
    last_lib = median_ns(*v, lib, sink);
    std::printf("%-34s %12.1f %14.1f %7.2fx\n", name, last_ours, last_lib, last_lib / last_ours);
  }
  std::printf("BENCH format_ns_ours=%.2f format_ns_std=%.2f ratio=%.2f checksum=%zu\n", last_ours, last_lib,
              last_lib / last_ours, sink);
  return 0;
}

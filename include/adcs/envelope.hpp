// envelope.hpp — the envelope of a campaign over time: for each time bin, the distribution across cases of each
// case's largest pointing error and largest wheel-speed norm within the bin. Built while the cases run, in memory
// independent of the number of cases (a histogram per time bin), and mergeable exactly (counts add up).
//
// Conventions: time bins of equal width over [0, duration]; the last sample (t = duration) joins the last bin.
//   Histograms over log10 of the value, `per_decade` bins a decade from 1e-12 to 1e6 (values below 1e-12,
//   zero included, count in the first bin, above 1e6 in the last). A band's percentile is the nearest-rank order
//   statistic located in its histogram bin and interpolated geometrically inside it: within a factor
//   10^(1/per_decade) of the exact order statistic, and clamped to the exact min and max kept beside.
#pragma once
#include <cstdint>
#include <vector>

#include "adcs/simulation.hpp"

namespace adcs {

/// The envelope's quantities.
enum EnvelopeQuantity { env_point_err_deg = 0, env_wheel_rpm_norm = 1, env_quantities = 2 };

/// One case's contribution: per time bin, the largest value of each quantity; a SampleSink of the run.
class EnvelopeSink : public SampleSink {
 public:
  EnvelopeSink(double duration, int bins);
  void on_sample(const Sample& s) override;
  Content content() const override { return Content::light; }  // t, the pointing error, the wheel speeds
  /// values[q * bins + b]; -1 for a bin without a sample.
  const std::vector<double>& values() const { return v_; }

 private:
  double duration_;
  int bins_;
  std::vector<double> v_;
};

struct EnvelopeBand {
  long cases = 0;
  double min = 0, p5 = 0, p50 = 0, p95 = 0, max = 0;
};

/// The accumulation across cases.
class Envelope {
 public:
  static constexpr int per_decade = 40;
  static constexpr double log_lo = -12, log_hi = 6;
  Envelope(double duration, int bins);
  /// Adds one case's EnvelopeSink::values() (bins with -1 are skipped).
  void add(const std::vector<double>& case_values);
  EnvelopeBand band(int quantity, int bin) const;
  int bins() const { return bins_; }
  double duration() const { return duration_; }

 private:
  int hist_index(double v) const;
  double duration_;
  int bins_, hbins_;
  std::vector<std::uint32_t> counts_;  // [(q * bins + b) * hbins + h]
  std::vector<double> min_, max_;      // [q * bins + b]
  std::vector<long> n_;
};

}  // namespace adcs

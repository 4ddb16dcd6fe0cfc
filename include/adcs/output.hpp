// output.hpp — the CSV time series of a run, streamed, and atomic files (temporary name, renamed when complete).
//
// Columns (names are part of the interface; plots, users and tests rely on them):
//   t_s, nu_deg, r_i_{x,y,z}_m, v_i_{x,y,z}_m_s, q_b_i_{w,x,y,z}, w_b_bi_{x,y,z}_rad_s, s_b_{x,y,z},
//   point_err_deg, tau_rw_{x,y,z}_Nm, Omega_rw_{x,y,z}_rpm, h_rw_norm_Nms, b_b_{x,y,z}_nT, b_norm_nT,
//   tau_mtq_{x,y,z}_Nm, m_mtq_{x,y,z}_Am2, yaw_b_i_deg, pitch_b_i_deg, roll_b_i_deg,
//   yaw_b_e_deg, pitch_b_e_deg, roll_b_e_deg
// preceded by '#' lines: epoch, frames, quaternion order, Euler sequence, `# s_i = x y z`.
// Numbers are the shortest decimal text that round-trips the double (std::to_chars).
#pragma once
#include <cstdio>
#include <string>

#include "adcs/simulation.hpp"

namespace adcs {

/// A file written under `<path>.tmp` and renamed to `path` by commit(); removed if destroyed uncommitted.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws IoError
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(const char* data, std::size_t n);  // throws IoError
  void write(const std::string& s) { write(s.data(), s.size()); }
  void commit();  // flush, close, rename; throws IoError
  void discard();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

/// Writes `text` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& text);

class CsvWriter final : public SampleSink {
 public:
  CsvWriter(const std::string& path, const Scenario& sc, const Vec3& s_i);
  void on_sample(const Sample& s) override;
  void commit();  // writes what is buffered, then renames
  long rows() const { return rows_; }

 private:
  AtomicFile file_;
  std::string buf_;
  long rows_ = 0;
};

/// Shortest round-trip decimal text of a double.
std::string format_double(double x);
void append_double(std::string& out, double x);

}  // namespace adcs

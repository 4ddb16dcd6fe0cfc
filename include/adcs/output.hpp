// output.hpp — the CSV time series of a run, streamed, and atomic files (temporary name, renamed when complete).
//
// Columns (names are part of the interface; plots, users and tests rely on them):
//   t_s, nu_deg, r_i_{x,y,z}_m, v_i_{x,y,z}_m_s, q_b_i_{w,x,y,z}, w_b_bi_{x,y,z}_rad_s, s_b_{x,y,z},
//   point_err_deg, tau_rw_{x,y,z}_Nm, Omega_rw_{x,y,z}_rpm, h_rw_norm_Nms, b_b_{x,y,z}_nT, b_norm_nT,
//   tau_mtq_{x,y,z}_Nm, m_mtq_{x,y,z}_Am2, yaw_b_i_deg, pitch_b_i_deg, roll_b_i_deg,
//   yaw_b_e_deg, pitch_b_e_deg, roll_b_e_deg,
//   then (the environment, appended after the assignment's columns): s_i_{x,y,z}, sun_fraction,
//   tau_gg_{x,y,z}_Nm, tau_rmd_{x,y,z}_Nm, tau_aero_{x,y,z}_Nm, tau_srp_{x,y,z}_Nm, tau_dist_{x,y,z}_Nm,
//   then (the flight software's view): meas_s_b_{x,y,z}, sun_valid, meas_w_b_bi_{x,y,z}_rad_s,
//   meas_b_b_{x,y,z}_nT, mode
// preceded by '#' lines: epoch, frames, quaternion order, Euler sequence, `# s_i = x y z`.
// Numbers are the shortest decimal text that round-trips the double (write_shortest: std::to_chars's text).
#pragma once
#include <array>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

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

/// Streams samples to a CSV file. Formatting (the costly part: ~40 numbers a row) runs on a second thread, fed in
/// batches of `batch_rows` samples through a one-slot hand-off, so memory stays bounded (three batches) whatever
/// the run's length, and the rows come out in order: the file is byte-identical to a single-threaded write.
class CsvWriter final : public SampleSink {
 public:
  static constexpr std::size_t batch_rows = 2048;
  CsvWriter(const std::string& path, const Scenario& sc, const Vec3& s_i);
  ~CsvWriter() override;  // without commit(): stops the thread, removes the temporary file
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  void on_sample(const Sample& s) override;  // rethrows a write error of the formatting thread (IoError)
  void commit();  // writes what is pending, then renames; throws IoError

 private:
  void hand_off();
  void writer_loop();
  void stop_writer();
  void format_row(std::string& out, const Sample& s);  // writer thread only (its column cache)

  /// The last value written in each column and its text: a value with the same bits as the row before (44 % of
  /// the values of a settled 24-h run: the held attitude, the constant Sun, the zero torques) is copied, not
  /// formatted again; nor is one with the bits of its twin column in the row (the ideal sensors' readings, the
  /// truth's: output.cpp). std::to_chars's text is a function of the bits, so the file is the same byte for byte.
  struct ColumnText {
    std::uint64_t bits = 0;
    unsigned char len = 0;  // 0: nothing cached yet
    char text[31];
  };
  std::vector<ColumnText> column_text_;

  AtomicFile file_;
  std::vector<Sample> pending_;  // filled by the simulation thread
  std::vector<Sample> slot_;     // handed to the writer thread (guarded by mutex_)
  bool slot_full_ = false, stop_ = false;
  std::exception_ptr error_;     // first error of the writer thread (guarded by mutex_)
  std::mutex mutex_;
  std::condition_variable cv_;
  std::thread writer_;
};

/// The CSV's columns, in order (the header line's names), and the values of one row: the one place where the
/// units are converted for the CSV (deg, RPM, nT), so that every reader of a sample in CSV units (the CSV
/// writer, the Python binding's arrays) computes bit-identical numbers.
inline constexpr std::size_t csv_column_count = 72;
const std::array<const char*, csv_column_count>& csv_columns();
/// Writes the row of `s` into out[0 .. csv_column_count).
void csv_row(const Sample& s, double* out);

/// Shortest round-trip decimal text of a double.
std::string format_double(double x);
void append_double(std::string& out, double x);

}  // namespace adcs

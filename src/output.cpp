// output.cpp — atomic files and the streamed CSV writer (see output.hpp).
#include "adcs/output.hpp"

#include <cerrno>
#include <array>
#include <charconv>
#include <cstring>

#include "adcs/error.hpp"
#include "adcs/shortest_double.hpp"
#include "adcs/units.hpp"

namespace adcs {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw IoError("cannot create \"" + tmp_ + "\": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::write(const char* data, std::size_t n) {
  if (!f_) throw IoError("\"" + path_ + "\" is already closed");
  if (std::fwrite(data, 1, n, f_) != n) throw IoError("cannot write \"" + tmp_ + "\": " + std::strerror(errno));
}

void AtomicFile::commit() {
  if (!f_) throw IoError("\"" + path_ + "\" is already closed");
  const bool ok = std::fflush(f_) == 0;
  const int e = errno;
  std::fclose(f_);
  f_ = nullptr;
  if (!ok) {
    std::remove(tmp_.c_str());
    throw IoError("cannot write \"" + tmp_ + "\": " + std::strerror(e));
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int e2 = errno;
    std::remove(tmp_.c_str());
    throw IoError("cannot rename \"" + tmp_ + "\" to \"" + path_ + "\": " + std::strerror(e2));
  }
}

void AtomicFile::discard() {
  if (f_) {
    std::fclose(f_);
    f_ = nullptr;
    std::remove(tmp_.c_str());
  }
}

void write_file_atomic(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.write(text);
  f.commit();
}

void append_double(std::string& out, double x) {
  char buf[shortest_double_max_chars];
  out.append(buf, write_shortest(buf, x));
}

std::string format_double(double x) {
  std::string s;
  append_double(s, x);
  return s;
}

namespace {
constexpr std::array<const char*, csv_column_count> kColumns = {
      "t_s", "nu_deg", "r_i_x_m", "r_i_y_m", "r_i_z_m", "v_i_x_m_s", "v_i_y_m_s", "v_i_z_m_s",
      "q_b_i_w", "q_b_i_x", "q_b_i_y", "q_b_i_z", "w_b_bi_x_rad_s", "w_b_bi_y_rad_s", "w_b_bi_z_rad_s",
      "s_b_x", "s_b_y", "s_b_z", "point_err_deg", "tau_rw_x_Nm", "tau_rw_y_Nm", "tau_rw_z_Nm",
      "Omega_rw_x_rpm", "Omega_rw_y_rpm", "Omega_rw_z_rpm", "h_rw_norm_Nms", "b_b_x_nT", "b_b_y_nT", "b_b_z_nT",
      "b_norm_nT", "tau_mtq_x_Nm", "tau_mtq_y_Nm", "tau_mtq_z_Nm", "m_mtq_x_Am2", "m_mtq_y_Am2", "m_mtq_z_Am2",
      "yaw_b_i_deg", "pitch_b_i_deg", "roll_b_i_deg", "yaw_b_e_deg", "pitch_b_e_deg", "roll_b_e_deg",
      "s_i_x", "s_i_y", "s_i_z", "sun_fraction", "tau_gg_x_Nm", "tau_gg_y_Nm", "tau_gg_z_Nm",
      "tau_rmd_x_Nm", "tau_rmd_y_Nm", "tau_rmd_z_Nm", "tau_aero_x_Nm", "tau_aero_y_Nm", "tau_aero_z_Nm",
      "tau_srp_x_Nm", "tau_srp_y_Nm", "tau_srp_z_Nm", "tau_dist_x_Nm", "tau_dist_y_Nm", "tau_dist_z_Nm",
      "meas_s_b_x", "meas_s_b_y", "meas_s_b_z", "sun_valid", "meas_w_b_bi_x_rad_s", "meas_w_b_bi_y_rad_s",
      "meas_w_b_bi_z_rad_s", "meas_b_b_x_nT", "meas_b_b_y_nT", "meas_b_b_z_nT", "mode"};
static_assert(kColumns.back() != nullptr, "csv_column_count exceeds the column names");

// A column's twin: an earlier column of the row that often holds the same value (the ideal sensors' readings are
// the truth; the disturbance sum is its one torque when only one is on; the Euler pitch and roll of the body
// against PEF are those against TEME whenever the turn about Z by GMST leaves the DCM's third column's bits,
// which it mostly does: 100 % of roll's and 74 % of pitch's rows in case4000). Where the bits are the same, the twin's
// text is copied (the text is a function of the bits: the file is the same byte for byte). -1: none.
constexpr std::array<int, csv_column_count> make_twins() {
  std::array<int, csv_column_count> t{};
  for (auto& x : t) x = -1;
  for (int k = 0; k < 3; ++k) {
    t[61 + k] = 15 + k;  // meas_s_b_*: s_b_*
    t[65 + k] = 12 + k;  // meas_w_b_bi_*: w_b_bi_*
    t[68 + k] = 26 + k;  // meas_b_b_*: b_b_*
    t[58 + k] = 46 + k;  // tau_dist_*: tau_gg_*
  }
  t[40] = 37;  // pitch_b_e_deg: pitch_b_i_deg
  t[41] = 38;  // roll_b_e_deg: roll_b_i_deg
  return t;
}
constexpr std::array<int, csv_column_count> kTwin = make_twins();
constexpr bool same_name(const char* a, const char* b) {
  while (*a && *a == *b) ++a, ++b;
  return *a == *b;
}
static_assert(same_name(kColumns[61], "meas_s_b_x") && same_name(kColumns[15], "s_b_x") &&
                  same_name(kColumns[65], "meas_w_b_bi_x_rad_s") && same_name(kColumns[12], "w_b_bi_x_rad_s") &&
                  same_name(kColumns[68], "meas_b_b_x_nT") && same_name(kColumns[26], "b_b_x_nT") &&
                  same_name(kColumns[58], "tau_dist_x_Nm") && same_name(kColumns[46], "tau_gg_x_Nm") &&
                  same_name(kColumns[40], "pitch_b_e_deg") && same_name(kColumns[37], "pitch_b_i_deg") &&
                  same_name(kColumns[41], "roll_b_e_deg") && same_name(kColumns[38], "roll_b_i_deg"),
              "the twins' columns moved");
}  // namespace

const std::array<const char*, csv_column_count>& csv_columns() { return kColumns; }

void csv_row(const Sample& s, double* o) {
  using namespace units;
  std::size_t k = 0;  // ends at csv_column_count (tests/test_output.cpp checks the row against the header)
  auto put = [o, &k](double v) { o[k++] = v; };
  auto put3 = [&put](const Vec3& v, double scale) {
    put(v[0] * scale);
    put(v[1] * scale);
    put(v[2] * scale);
  };
  put(s.t);
  put(rad_to_deg(s.orbit.nu));
  put3(s.orbit.r_i, 1);
  put3(s.orbit.v_i, 1);
  for (int i = 0; i < 4; ++i) put(s.q_b_i[i]);
  put3(s.w_b_bi, 1);
  put3(s.s_b, 1);
  put(rad_to_deg(s.point_err));
  put3(s.tau_rw_b, 1);
  put3(s.Omega_rw, 1.0 / rpm);
  put(s.h_rw_norm);
  put3(s.b_b, 1.0 / nT);
  put(s.b_b.norm() / nT);
  put3(s.tau_mtq_b, 1);
  put3(s.m_mtq_b, 1);
  put(rad_to_deg(s.euler_b_i.yaw));
  put(rad_to_deg(s.euler_b_i.pitch));
  put(rad_to_deg(s.euler_b_i.roll));
  put(rad_to_deg(s.euler_b_e.yaw));
  put(rad_to_deg(s.euler_b_e.pitch));
  put(rad_to_deg(s.euler_b_e.roll));
  put3(s.s_i, 1);
  put(s.sun_fraction);
  put3(s.tau_gg_b, 1);
  put3(s.tau_rmd_b, 1);
  put3(s.tau_aero_b, 1);
  put3(s.tau_srp_b, 1);
  put3(s.tau_gg_b + s.tau_rmd_b + s.tau_aero_b + s.tau_srp_b, 1);
  put3(s.meas_s_b, 1);
  put(s.sun_valid ? 1 : 0);
  put3(s.meas_w_b_bi, 1);
  put3(s.meas_b_b, 1.0 / nT);
  put(s.mode);
}

CsvWriter::CsvWriter(const std::string& path, const Scenario& sc, const Vec3& s_i) : file_(path) {
  std::string h;
  h += "# sunsim run \"" + sc.name + "\"\n";
  h += "# epoch_utc = " + format_utc(sc.epoch_utc) + " (t_s counts seconds from it; UT1 = UTC)\n";
  h += "# frames: i = TEME (inertial), e = PEF (TEME turned about Z by GMST), b = body (+X toward the Sun)\n";
  h += "# quaternion q_b_i: Hamilton, scalar first (w, x, y, z); D_b_i rotates inertial components into body\n";
  h += "# Euler angles: ZYX (yaw about Z, then pitch about Y, then roll about X) of D_b_i and of D_b_e\n";
  h += "# tau_rw: torque applied to the wheels (body feels the opposite); tau_mtq = m_mtq x b_b\n";
  h += "# s_b: the true Sun direction in body; s_i_*: the Sun at each row; sun_fraction: shadow function (1 sunlit);"
       " tau_gg/rmd/aero/srp: disturbance torques on the body (body frame), tau_dist their sum\n";
  h += "# meas_*: what the flight software measured (meas_s_b zero when sun_valid is 0); mode: the flight"
       " software's mode (-1: a controller without modes)\n";
  h += std::string("# modes = ") + mode_legend + "\n";
  h += "# s_i = ";
  append_double(h, s_i[0]);
  h += ' ';
  append_double(h, s_i[1]);
  h += ' ';
  append_double(h, s_i[2]);
  h += '\n';
  for (const char* c : csv_columns()) {
    h += c;
    h += ',';
  }
  h.back() = '\n';
  file_.write(h);
  pending_.reserve(batch_rows);
  writer_ = std::thread([this] { writer_loop(); });
}

CsvWriter::~CsvWriter() { stop_writer(); }

void CsvWriter::stop_writer() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lk(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  writer_.join();
}

void CsvWriter::writer_loop() {
  std::vector<Sample> batch;
  std::string text;
  for (;;) {
    {
      std::unique_lock<std::mutex> lk(mutex_);
      cv_.wait(lk, [this] { return slot_full_ || stop_; });
      if (!slot_full_) return;  // stopped with nothing left
      batch.swap(slot_);
      slot_full_ = false;
    }
    cv_.notify_all();
    try {
      text.clear();
      for (const Sample& s : batch) format_row(text, s);
      file_.write(text);
    } catch (...) {
      std::lock_guard<std::mutex> lk(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    batch.clear();
  }
}

void CsvWriter::hand_off() {
  std::unique_lock<std::mutex> lk(mutex_);
  cv_.wait(lk, [this] { return !slot_full_ || error_; });
  if (error_) std::rethrow_exception(error_);
  slot_.swap(pending_);
  slot_full_ = true;
  lk.unlock();
  cv_.notify_all();
  pending_.clear();
  pending_.reserve(batch_rows);
}

void CsvWriter::on_sample(const Sample& s) {
  pending_.push_back(s);
  if (pending_.size() >= batch_rows) hand_off();
}

void CsvWriter::commit() {
  if (!pending_.empty()) hand_off();
  stop_writer();  // drains the slot, then ends
  if (error_) std::rethrow_exception(error_);
  file_.commit();
}

void CsvWriter::format_row(std::string& o, const Sample& s) {
  double row[csv_column_count];
  csv_row(s, row);
  if (column_text_.size() != csv_column_count) column_text_.assign(csv_column_count, ColumnText{});
  char line[csv_column_count * 32];  // a shortest round-trip double is at most 24 characters
  char* p = line;
  for (std::size_t c = 0; c < csv_column_count; ++c) {
    ColumnText& ct = column_text_[c];
    std::uint64_t bits;
    std::memcpy(&bits, &row[c], sizeof bits);
    if (ct.len == 0 || bits != ct.bits) {
      const int tw = kTwin[c];
      if (tw >= 0 && column_text_[tw].bits == bits) {  // the twin's text, formatted above in this row
        const ColumnText& tt = column_text_[tw];
        std::memcpy(ct.text, tt.text, sizeof ct.text);
        ct.len = tt.len;
      } else {
        ct.len = static_cast<unsigned char>(write_shortest(ct.text, row[c]) - ct.text);
      }
      ct.bits = bits;
    }
    std::memcpy(p, ct.text, shortest_double_max_chars);  // a fixed size (no call); the line has the room
    p += ct.len;
    *p++ = ',';
  }
  p[-1] = '\n';
  o.append(line, p);
}

}  // namespace adcs

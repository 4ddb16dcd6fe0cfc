// test_output.cpp — CSV and atomic files (output.hpp).
//
// 1. Numbers round-trip a double exactly (std::to_chars shortest form, C++17 guarantee).
// 2. An atomic file appears only on commit(); destroyed uncommitted it leaves neither the file nor its .tmp.
// 3. The CSV header has exactly the column names of the interface, after '#' lines that state the conventions
//    and the Sun vector.
// 4. csv_row fills exactly csv_column_count values, one per header name (a sentinel after them stays untouched).
// 5. The CSV writer's text of every value is std::to_chars's, whether formatted, kept from the row before or copied
//    from its twin column (rows where the twins hold, miss by an ulp, or hold other columns' bits).
#include <catch2/catch.hpp>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>
#include <unistd.h>

#include "adcs/output.hpp"
#include "cli_util.hpp"

using namespace adcs;

namespace {
bool exists(const std::string& p) { return testutil::file_exists(p); }
std::string tmpdir() { return testutil::make_temp_dir(); }
}  // namespace

TEST_CASE("numbers round-trip a double", "[output]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e9, 1e9);
  for (int i = 0; i < 10000; ++i) {
    const double x = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
    const std::string s = format_double(x);
    double y = 0;
    std::from_chars(s.data(), s.data() + s.size(), y);
    REQUIRE(y == x);
  }
}

TEST_CASE("atomic files appear only when complete", "[output]") {
  const std::string d = tmpdir();
  {
    AtomicFile f(d + "/a.txt");
    f.write("partial");
    CHECK(exists(d + "/a.txt.tmp"));
    CHECK_FALSE(exists(d + "/a.txt"));
  }  // destroyed uncommitted (an error, an interrupt)
  CHECK_FALSE(exists(d + "/a.txt"));
  CHECK_FALSE(exists(d + "/a.txt.tmp"));
  write_file_atomic(d + "/b.txt", "done\n");
  CHECK(exists(d + "/b.txt"));
  CHECK_FALSE(exists(d + "/b.txt.tmp"));
  std::remove((d + "/b.txt").c_str());
  ::rmdir(d.c_str());
}

TEST_CASE("the CSV header names the columns of the interface", "[output]") {
  const std::string d = tmpdir(), p = d + "/r.csv";
  Scenario sc;
  sc.name = "r";
  {
    CsvWriter w(p, sc, Vec3(0.25, 0.5, 0.8));
    w.commit();
  }
  std::ifstream in(p);
  std::string line, header, s_i;
  while (std::getline(in, line)) {
    if (line.rfind("# s_i = ", 0) == 0) s_i = line;
    if (!line.empty() && line[0] != '#') {
      header = line;
      break;
    }
  }
  CHECK(s_i == "# s_i = 0.25 0.5 0.8");
  CHECK(header ==
        "t_s,nu_deg,r_i_x_m,r_i_y_m,r_i_z_m,v_i_x_m_s,v_i_y_m_s,v_i_z_m_s,q_b_i_w,q_b_i_x,q_b_i_y,q_b_i_z,"
        "w_b_bi_x_rad_s,w_b_bi_y_rad_s,w_b_bi_z_rad_s,s_b_x,s_b_y,s_b_z,point_err_deg,"
        "tau_rw_x_Nm,tau_rw_y_Nm,tau_rw_z_Nm,Omega_rw_x_rpm,Omega_rw_y_rpm,Omega_rw_z_rpm,h_rw_norm_Nms,"
        "b_b_x_nT,b_b_y_nT,b_b_z_nT,b_norm_nT,tau_mtq_x_Nm,tau_mtq_y_Nm,tau_mtq_z_Nm,"
        "m_mtq_x_Am2,m_mtq_y_Am2,m_mtq_z_Am2,yaw_b_i_deg,pitch_b_i_deg,roll_b_i_deg,"
        "yaw_b_e_deg,pitch_b_e_deg,roll_b_e_deg,"
        // the environment's columns, appended after the assignment's
        "s_i_x,s_i_y,s_i_z,sun_fraction,tau_gg_x_Nm,tau_gg_y_Nm,tau_gg_z_Nm,tau_rmd_x_Nm,tau_rmd_y_Nm,tau_rmd_z_Nm,"
        "tau_aero_x_Nm,tau_aero_y_Nm,tau_aero_z_Nm,tau_srp_x_Nm,tau_srp_y_Nm,tau_srp_z_Nm,"
        "tau_dist_x_Nm,tau_dist_y_Nm,tau_dist_z_Nm,"
        // what the flight software saw, and its mode
        "meas_s_b_x,meas_s_b_y,meas_s_b_z,sun_valid,meas_w_b_bi_x_rad_s,meas_w_b_bi_y_rad_s,meas_w_b_bi_z_rad_s,"
        "meas_b_b_x_nT,meas_b_b_y_nT,meas_b_b_z_nT,mode");
  std::remove(p.c_str());
  ::rmdir(d.c_str());
}

TEST_CASE("csv_row fills one value per column", "[output]") {
  Sample smp{};
  smp.q_b_i = Vec4(1, 0, 0, 0);
  std::vector<double> row(csv_column_count + 1, -12345.0);
  csv_row(smp, row.data());
  CHECK(row.back() == -12345.0);
  for (std::size_t k = 0; k < csv_column_count; ++k) {
    INFO(csv_columns()[k]);
    CHECK(row[k] != -12345.0);
  }
  CHECK(row[8] == 1.0);  // q_b_i_w
}

TEST_CASE("the CSV's text is each value's own, whether formatted, kept from the row before or a twin's", "[output]") {
  // CsvWriter copies the text of a value with the bits of the row before, and of one with the bits of its twin
  // column in the row (the ideal sensors' readings are the truth's; the disturbance sum is the gravity gradient
  // alone; the pitch and roll against PEF are those against TEME). Rows where those hold, where they miss by one
  // ulp, and where the twin holds another column's bits: every field of the file must be std::to_chars's text of
  // csv_row's value.
  const std::string d = tmpdir(), p = d + "/t.csv";
  Scenario sc;
  sc.name = "t";
  std::mt19937_64 gen(20261225);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  std::vector<std::vector<double>> expected;
  {
    CsvWriter w(p, sc, Vec3(0, 0, 1));
    Sample s{};
    s.q_b_i = Vec4(1, 0, 0, 0);
    for (int k = 0; k < 600; ++k) {
      s.t = 0.5 * k;
      const int kind = k % 5;
      if (kind != 2) {  // kind 2: every value as the row before
        s.s_b = Vec3(U(gen), U(gen), U(gen));
        s.w_b_bi = Vec3(U(gen), U(gen), U(gen)) * 1e-3;
        s.b_b = Vec3(U(gen), U(gen), U(gen)) * 3e-5;
        s.tau_gg_b = Vec3(U(gen), U(gen), U(gen)) * 1e-5;
        s.euler_b_i = {U(gen), U(gen), U(gen)};
      }
      s.euler_b_e = {U(gen), s.euler_b_i.pitch, s.euler_b_i.roll};
      s.meas_s_b = s.s_b;
      s.meas_w_b_bi = s.w_b_bi;
      s.meas_b_b = s.b_b;
      if (kind == 1)  // one ulp off the twins
        for (int j = 0; j < 3; ++j) {
          s.meas_s_b[j] = std::nextafter(s.s_b[j], 10.0);
          s.meas_w_b_bi[j] = std::nextafter(s.w_b_bi[j], -10.0);
          s.meas_b_b[j] = std::nextafter(s.b_b[j], 10.0);
        }
      if (kind == 1) s.euler_b_e.pitch = std::nextafter(s.euler_b_i.pitch, 10.0);
      if (kind == 1) s.euler_b_e.roll = std::nextafter(s.euler_b_i.roll, -10.0);
      if (kind == 3) s.euler_b_e.roll = s.euler_b_i.pitch;
      if (kind == 3) s.meas_s_b = Vec3(s.w_b_bi[1], s.b_b[2], s.s_b[0]);  // other columns' bits
      s.tau_rmd_b = kind == 4 ? Vec3(1e-7, 0, 0) : Vec3(0, 0, 0);  // the sum then not the gravity gradient's
      std::vector<double> row(csv_column_count);
      csv_row(s, row.data());
      expected.push_back(row);
      w.on_sample(s);
    }
    w.commit();
  }
  std::ifstream in(p);
  std::string line;
  bool header = true;
  std::size_t r = 0;
  long fields = 0, wrong = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    REQUIRE(r < expected.size());
    std::stringstream ss(line);
    std::string field;
    for (std::size_t c = 0; c < csv_column_count; ++c) {
      REQUIRE(std::getline(ss, field, ','));
      char buf[64];
      const auto res = std::to_chars(buf, buf + sizeof buf, expected[r][c]);
      ++fields;
      if (field != std::string(buf, res.ptr)) {
        if (wrong++ < 3) UNSCOPED_INFO("row " << r << " column " << csv_columns()[c] << ": " << field);
      }
    }
    ++r;
  }
  CHECK(r == expected.size());
  CHECK(fields == 600L * static_cast<long>(csv_column_count));
  CHECK(wrong == 0);
  std::remove(p.c_str());
  ::rmdir(d.c_str());
}

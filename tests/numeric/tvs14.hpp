// Test data: the report's TVS car (Tables 2-7) built from the clean transcription
// shared/reference/tvs14.json, plus small helpers shared by the numeric tests.
#pragma once

#include <complex>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "deck/model.hpp"
#include "numeric/component_data.hpp"

namespace dynalist::numeric::testing {

inline const nlohmann::json& tvs14_json() {
  static const nlohmann::json j = [] {
    std::ifstream in(std::string(DYNALIST_SOURCE_DIR) + "/tests/data/reference/tvs14.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

// The JSON lists matrices by rows; Dense is column-major.
inline deck::Matrix rows_to_matrix(const nlohmann::json& rows) {
  const int r = static_cast<int>(rows.size());
  const int c = r == 0 ? 0 : static_cast<int>(rows[0].size());
  deck::Matrix m(r, c);
  for (int i = 0; i < r; ++i) {
    for (int j = 0; j < c; ++j)
      m(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
  }
  return m;
}

inline deck::Component truck() {
  const auto& t = tvs14_json()["truck_component"];
  deck::Component c;
  c.comnam = t["comnam"].get<double>();
  c.nj = t["nj"].get<int>();
  c.ncon = t["ncon"].get<int>();
  c.nrigs = t["nrigs"].get<int>();
  c.nfree = t["nfree"].get<int>();
  c.amass = rows_to_matrix(t["table2_mass"]);
  c.damp = rows_to_matrix(t["table3_damping"]);
  c.stiff = rows_to_matrix(t["table4_stiffness"]);
  c.phi = rows_to_matrix(t["table5_phi"]);
  c.ncorcn = t["free_coordinates"].get<std::vector<int>>();
  return c;
}

inline deck::Component body() {
  const auto& t = tvs14_json()["body_component"];
  deck::Component c;
  c.comnam = t["comnam"].get<double>();
  c.nj = t["nj"].get<int>();
  c.ncon = t["ncon"].get<int>();
  c.nrigs = t["nrigs"].get<int>();
  c.nfree = t["nfree"].get<int>();
  c.amass = rows_to_matrix(t["table6_mass"]);
  c.damp = rows_to_matrix(t["damping"]);
  c.stiff = rows_to_matrix(t["stiffness"]);
  c.phi = rows_to_matrix(t["phi"]);
  return c;
}

// Table 7: PRENAM 1, 2, 1; G; IARANG.
inline deck::Segment3 table7() {
  const auto& t = tvs14_json()["table7"];
  deck::Segment3 s;
  s.prenam = t["prenam"].get<std::vector<double>>();
  s.ncomp = static_cast<int>(s.prenam.size());
  s.nrowg = t["nrowg"].get<int>();
  s.g = rows_to_matrix(t["G"]);
  s.iarang = t["iarang"].get<std::vector<int>>();
  return s;
}

// The segment-2 edit behind Table 9: truck modes 1..6, no body modes.
inline deck::Segment2 table9_edit() {
  const auto& t = tvs14_json()["segment2_for_table9"];
  deck::Segment2 s;
  s.nmode2 = t["nmode2"].get<std::vector<int>>();
  s.modes = {t["modes_component_1"].get<std::vector<int>>(), {}};
  return s;
}

inline std::vector<std::complex<double>> pairs_to_complex(const nlohmann::json& list) {
  std::vector<std::complex<double>> out;
  for (const auto& p : list) out.emplace_back(p[0].get<double>(), p[1].get<double>());
  return out;
}

// printf("%.<digits>E"), what 1P E-format prints for these magnitudes.
inline std::string e_format(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*E", digits, v);
  return buf;
}

inline double relative_difference(std::complex<double> a, std::complex<double> b) {
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

}  // namespace dynalist::numeric::testing

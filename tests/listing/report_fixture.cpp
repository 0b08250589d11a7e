// Reads tests/data/reference/tvs14.json (a copy of the report transcription).
#include "report_fixture.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace dynalist::listing::testing {
namespace {

using nlohmann::json;

const json& report() {
  static const json j =
      json::parse(read_text(std::string(DYNALIST_SOURCE_DIR) + "/tests/data/reference/tvs14.json"));
  return j;
}

// The transcription lists matrices as rows; the model is column-major.
deck::Matrix from_rows(const json& rows) {
  const int r = static_cast<int>(rows.size());
  const int c = r == 0 ? 0 : static_cast<int>(rows[0].size());
  deck::Matrix m(r, c);
  for (int i = 0; i < r; ++i) {
    for (int j = 0; j < c; ++j)
      m(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>();
  }
  return m;
}

deck::Component component(const json& c, const char* mass, const char* damp, const char* stiff,
                          const char* phi) {
  deck::Component out;
  out.comnam = c["comnam"].get<double>();
  out.nj = c["nj"].get<int>();
  out.ncon = c["ncon"].get<int>();
  out.nrigs = c["nrigs"].get<int>();
  out.nfree = c["nfree"].get<int>();
  out.amass = from_rows(c[mass]);
  out.damp = from_rows(c[damp]);
  out.stiff = from_rows(c[stiff]);
  out.phi = from_rows(c[phi]);
  out.ncorcn = c["free_coordinates"].get<std::vector<int>>();
  return out;
}

}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string golden(const std::string& name) {
  return read_text(std::string(DYNALIST_SOURCE_DIR) + "/golden/" + name);
}

deck::Component truck_component() {
  return component(report()["truck_component"], "table2_mass", "table3_damping", "table4_stiffness",
                   "table5_phi");
}

deck::Component body_component() {
  return component(report()["body_component"], "table6_mass", "damping", "stiffness", "phi");
}

deck::Segment3 table7_segment3() {
  const json& t = report()["table7"];
  deck::Segment3 s;
  s.prenam = t["prenam"].get<std::vector<double>>();
  s.ncomp = static_cast<int>(s.prenam.size());
  s.nrowg = t["nrowg"].get<int>();
  s.g = from_rows(t["G"]);
  s.iarang = t["iarang"].get<std::vector<int>>();
  return s;
}

numeric::SynthesisResult table9_result() {
  const json& t = report()["table9"];
  numeric::SynthesisResult r;
  for (const json& z : t["eigenvalues_in_printed_order"]) {
    numeric::Root root;
    root.lambda = {z[0].get<double>(), z[1].get<double>()};
    r.roots.push_back(root);
  }
  // METHOD.md: inside a conjugate pair, the negative imaginary part first.
  for (std::size_t k = 0; k + 1 < r.roots.size(); k += 2) {
    if (r.roots[k].lambda.imag() > r.roots[k + 1].lambda.imag())
      std::swap(r.roots[k], r.roots[k + 1]);
  }
  const json& root1 = t["eigenvector_root"];
  r.roots[0].lambda = {root1[0].get<double>(), root1[1].get<double>()};  // its 8-digit form
  for (const json& v : t["eigenvector"]) {
    r.roots[0].eigenvector.emplace_back(v[0].get<double>(), v[1].get<double>());
  }
  r.system_size = static_cast<int>(r.roots.size());
  return r;
}

}  // namespace dynalist::listing::testing

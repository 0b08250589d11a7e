// Numerically hostile but valid decks through the built binary (--json and the IFOUT=1
// listing): stiffness entries from 1E-12 to 1E12 in one matrix, a repeated root pair,
// rigid-body zero roots (a free body with lateral and yaw), and massless coordinates (METHOD.md,
// "Singular mass": free, rigid-body and constraint coordinates without mass, some without
// damping either). Every root must pass the residual
// check, in the JSON results and in the listing's residual table, and the roots away from the
// rigid-body zero cluster must be those of the directly coupled system (all modes are kept,
// so the synthesis is exact: METHOD.md).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <variant>

#include "../cli/process.hpp"
#include "deck/read.hpp"
#include "direct.hpp"
#include "numeric/segments.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;
using cdouble = std::complex<double>;

constexpr double kResidualLimit = 1e-8;

fs::path hostile(const std::string& name) {
  return source_dir() / "tests" / "faults" / "decks" / name;
}

struct BinaryRun {
  std::vector<cdouble> roots;
  std::vector<double> residuals;         // from the JSON results
  std::vector<double> listed_residuals;  // from the IFOUT=1 listing
  std::string listing;
};

BinaryRun run_binary(const fs::path& deck) {
  TempDir dir("hostile");
  const fs::path json = dir.path / "roots.json";
  const auto r = run_dynalist("run '" + deck.string() + "' --tape-dir '" +
                                  (dir.path / "t").string() + "' --json '" + json.string() + "'",
                              dir.path);
  EXPECT_EQ(r.status, 0) << r.err;
  BinaryRun out;
  out.listing = r.out;
  if (r.status != 0) return out;
  const auto results = nlohmann::json::parse(read_text(json));
  for (const auto& root : results.at("syntheses").at(0).at("roots")) {
    out.roots.emplace_back(root.at("real").get<double>(), root.at("imag").get<double>());
    out.residuals.push_back(root.at("residual").is_null() ? 1.0
                                                          : root.at("residual").get<double>());
  }
  // (1X,I5,1P2E15.7,1PE12.3) under "THE RESIDUAL OF EACH ROOT": the last field of each row.
  std::stringstream ss(r.out);
  bool in_table = false;
  for (std::string line; std::getline(ss, line);) {
    if (line.find("THE RESIDUAL OF EACH ROOT") != std::string::npos) {
      in_table = true;
      continue;
    }
    if (!in_table || line.find("ROOT") != std::string::npos) continue;
    if (line.size() < 48 || line[0] != ' ') break;
    out.listed_residuals.push_back(std::stod(line.substr(36)));
  }
  return out;
}

// The directly coupled system of the same deck, computed in-process from its components.
std::vector<cdouble> direct_roots(const fs::path& deck) {
  diag::Sink sink;
  const auto job = deck::read_deck_file(deck.string(), {}, sink);
  std::vector<numeric::ComponentData> file;
  for (const auto& step : job.steps) {
    if (const auto* s1 = std::get_if<deck::Segment1>(&step.body))
      file.push_back(numeric::compute_component_modes(s1->component).value());
    if (const auto* s3 = std::get_if<deck::Segment3>(&step.body))
      return reference::direct_coupled_roots(file, *s3);
  }
  return {};
}

void expect_residuals_pass(const BinaryRun& r) {
  ASSERT_FALSE(r.roots.empty());
  for (std::size_t k = 0; k < r.residuals.size(); ++k)
    EXPECT_LT(r.residuals[k], kResidualLimit) << "root " << k + 1 << " " << r.roots[k];
  ASSERT_EQ(r.listed_residuals.size(), r.roots.size())
      << "the IFOUT=1 listing shows one residual per root";
  for (std::size_t k = 0; k < r.listed_residuals.size(); ++k)
    EXPECT_LT(r.listed_residuals[k], kResidualLimit);
}

// Every root of `roots` at least `floor` in modulus has a direct root within rel_tol of it.
void expect_direct(const std::vector<cdouble>& roots, const std::vector<cdouble>& direct,
                   double floor, double rel_tol) {
  ASSERT_EQ(roots.size(), direct.size());
  for (const cdouble& z : roots) {
    if (std::abs(z) < floor) continue;
    double best = INFINITY;
    for (const cdouble& d : direct) best = std::min(best, std::abs(z - d));
    EXPECT_LT(best, rel_tol * std::abs(z)) << z;
  }
}

TEST(HostileDecks, EntriesFrom1EMinus12To1E12InOneMatrix) {
  const auto deck = hostile("hostile-wide-range.deck");
  const BinaryRun r = run_binary(deck);
  expect_residuals_pass(r);
  ASSERT_EQ(r.roots.size(), 8u);
  EXPECT_NEAR(std::abs(r.roots[0]), std::sqrt(2e12), 1e-3 * std::sqrt(2e12));  // the 1E12 link
  // The rigid-body zero pair is smeared to about sqrt(eps * 1E12) by rounding (in the direct
  // solution too): compare the roots above it.
  expect_direct(r.roots, direct_roots(deck), 1e-2, 1e-6);
}

TEST(HostileDecks, RepeatedRootPair) {
  const auto deck = hostile("hostile-repeated-roots.deck");
  const BinaryRun r = run_binary(deck);
  expect_residuals_pass(r);
  // Two of the three identical oscillators move against each other with the body still: the
  // fixed-base root -c/2m +- i sqrt(k/m - (c/2m)^2) twice over, with its conjugate.
  const cdouble fixed_base(-0.25, std::sqrt(100.0 - 0.0625));
  int twins = 0;
  for (const cdouble& z : r.roots)
    twins += std::abs(z - fixed_base) < 1e-8 * std::abs(fixed_base) ||
             std::abs(z - std::conj(fixed_base)) < 1e-8 * std::abs(fixed_base);
  EXPECT_EQ(twins, 4);
  expect_direct(r.roots, direct_roots(deck), 1e-3, 1e-9);
}

TEST(HostileDecks, RigidBodyZeroRoots) {
  const auto deck = hostile("hostile-rigid-body.deck");
  const BinaryRun r = run_binary(deck);
  expect_residuals_pass(r);
  ASSERT_EQ(r.roots.size(), 6u);
  int zeros = 0;
  for (const cdouble& z : r.roots) zeros += std::abs(z) < 1e-6;
  EXPECT_EQ(zeros, 4) << "lateral and yaw of the free body: two double zero roots";
  expect_direct(r.roots, direct_roots(deck), 1e-3, 1e-9);
}

// The three massless cases that the 1974 form answered wrongly with residuals of 1e-18.
// A mass on a spring and damper to a massless node on its own spring and damper: it printed
// -51.895 and +0.0579, a fake instability, and dropped the true pair as infinite.
TEST(HostileDecks, MassOnAMasslessNode) {
  const auto deck = hostile("massless-node.deck");
  const BinaryRun r = run_binary(deck);
  expect_residuals_pass(r);
  ASSERT_EQ(r.roots.size(), 3u);
  const cdouble truth[] = {
      {-51.17774394, 0.0}, {-0.61112803, -4.80356274}, {-0.61112803, 4.80356274}};
  for (const cdouble& t : truth) {
    double best = INFINITY;
    for (const cdouble& z : r.roots) best = std::min(best, std::abs(z - t));
    EXPECT_LT(best, 1e-7 * std::abs(t)) << t;
  }
  for (const cdouble& z : r.roots) EXPECT_LT(z.real(), 0.0) << "no fake instability: " << z;
  expect_direct(r.roots, direct_roots(deck), 0.0, 1e-9);
  // The node is shared by the two instances: the system's mass is singular, said in segment 3.
  for (const char* line :
       {"0THE SYSTEM MASS IS SINGULAR:    1 MASSLESS DIRECTION(S) IN THE COORDINATES U OF THE "
        "INSTANCES (PRENAM ORDER):\n",
        " DIRECTION    1:  1.00000E+00 U(2) OF INSTANCE 1  1.00000E+00 U(1) OF INSTANCE 2\n",
        " THEIR VELOCITIES ARE NOT STATES:    1 ROOT(S) AT INFINITY (NOT SOLVED FOR).\n"})
    EXPECT_NE(r.listing.find(line), std::string::npos) << line;
}

// A larger random system with massless constraint and rigid-body coordinates, every mode kept:
// the 1974 form printed more roots than the system has, one of them unstable.
TEST(HostileDecks, MasslessConstraintAndRigidBodyCoordinates) {
  const auto deck = hostile("massless-nonfree.deck");
  const BinaryRun r = run_binary(deck);
  expect_residuals_pass(r);
  expect_direct(r.roots, direct_roots(deck), 0.0, 1e-7);
  for (const cdouble& z : r.roots) EXPECT_LT(z.real(), 0.0) << z;
}

// Massless free coordinates, two of them undamped (static vectors on the tape), every mode
// kept: full retention must stay exact for the massless part.
TEST(HostileDecks, MasslessFreeCoordinatesSomeUndamped) {
  const auto deck = hostile("massless-free.deck");
  const BinaryRun r = run_binary(deck);
  expect_residuals_pass(r);
  expect_direct(r.roots, direct_roots(deck), 0.0, 1e-7);
  // Truck free coordinates 1, 2, 3 (U(2), U(4), U(5)) are massless, 2 and 3 undamped too.
  for (const char* line :
       {"0THE FREE MASS MATRIX IS SINGULAR: RANK    3 OF    6.    3 MASSLESS DIRECTION(S) IN THE "
        "COMPONENT COORDINATES U:\n",
        " DIRECTION    1:  1.00000E+00 U(2)\n", " DIRECTION    2:  1.00000E+00 U(4)\n",
        " DIRECTION    3:  1.00000E+00 U(5)\n",
        " THEIR VELOCITIES ARE NOT STATES:    7 FINITE MODES,    5 ROOT(S) AT INFINITY (NOT SOLVED "
        "FOR).\n",
        "     2 STATIC VECTOR(S) OF THE MASSLESS, UNDAMPED COORDINATES GO WITH THE MODES TO "
        "SEGMENT 3.\n"})
    EXPECT_NE(r.listing.find(line), std::string::npos) << line;
}

}  // namespace
}  // namespace dynalist::testing

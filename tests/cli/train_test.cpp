// The train decks of tools/make-train-deck run through the built program and give the right
// roots: one car with six truck modes kept is Table 9 (the EIGENVALUES block byte for byte);
// the root count is 2 * 2N + 2N * keep; and with every mode kept a two-car train's roots equal
// those of the directly coupled train, assembled here independently of the program's G and
// IARANG handling: from the physics the generator documents (truck u7 = y +- 41.5 psi,
// u8 = psi; coupler ends at y -+ 50 psi), with the deck's own component matrices.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <string>
#include <vector>

#include "deck/read.hpp"
#include "numeric/segments.hpp"
#include "process.hpp"

namespace dynalist::testing {
namespace {

using cdouble = std::complex<double>;

// Writes the deck of an n-car train with `keep` truck modes; returns its path.
std::filesystem::path make_train(const TempDir& dir, int cars, int keep) {
  auto deck = dir.path / ("train" + std::to_string(cars) + "-" + std::to_string(keep) + ".deck");
  std::string cmd = "python3 '" + (source_dir() / "tools" / "make-train-deck").string() + "' " +
                    std::to_string(cars) + " --keep " + std::to_string(keep) + " -o '" +
                    deck.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return deck;
}

ProcessResult run_deck(const TempDir& dir, const std::filesystem::path& deck) {
  return run_dynalist("run --reproducible --tape-dir '" + (dir.path / "tapes").string() + "' '" +
                          deck.string() + "'",
                      dir.path);
}

// The EIGENVALUES block of a listing: its title line and the (1X,1P2E14.6) lines after it.
std::vector<std::string> eigenvalue_lines(const std::string& listing) {
  std::istringstream in(listing);
  std::vector<std::string> out;
  bool inside = false;
  for (std::string l; std::getline(in, l);) {
    if (!inside) {
      inside = l == "1EIGENVALUES";
      if (inside) out.push_back(l);
      continue;
    }
    std::istringstream fields(l);
    double re = 0, im = 0;
    std::string rest;
    if (l.size() != 29 || l[0] != ' ' || !(fields >> re >> im) || (fields >> rest)) break;
    out.push_back(l);
  }
  return out;
}

std::vector<cdouble> parse_roots(const std::vector<std::string>& block) {
  std::vector<cdouble> roots;
  for (std::size_t k = 1; k < block.size(); ++k) {
    std::istringstream fields(block[k]);
    double re = 0, im = 0;
    fields >> re >> im;
    roots.emplace_back(re, im);
  }
  return roots;
}

// Largest distance from a root of `a` to its nearest unused root of `b`, relative to the
// largest modulus (both sets must have the same size).
double root_set_distance(const std::vector<cdouble>& a, const std::vector<cdouble>& b) {
  if (a.size() != b.size()) return INFINITY;
  double scale = 0;
  for (auto z : b) scale = std::max(scale, std::abs(z));
  std::vector<bool> used(b.size(), false);
  double worst = 0;
  for (auto z : a) {
    std::size_t best = b.size();
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (!used[k] && (best == b.size() || std::abs(b[k] - z) < std::abs(b[best] - z))) best = k;
    }
    used[best] = true;
    worst = std::max(worst, std::abs(b[best] - z) / scale);
  }
  return worst;
}

Eigen::MatrixXd to_eigen(const deck::Matrix& m) {
  return Eigen::Map<const Eigen::MatrixXd>(m.data.data(), m.rows, m.cols);
}

// The directly coupled train of `cars` cars, assembled from the physics: independent
// coordinates per car (y, psi, then 6 free coordinates of the front truck, 6 of the rear).
// truck, body, coupler are the deck's components 1.00, 2.00, 3.00 (spatial matrices).
std::vector<cdouble> directly_coupled_train(int cars, const deck::Component& truck,
                                            const deck::Component& body,
                                            const deck::Component& coupler) {
  const int per_car = 14;
  const int n = per_car * cars;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), c = m, k = m;
  auto add = [&](const deck::Component& comp, const Eigen::MatrixXd& l) {
    m += l.transpose() * to_eigen(comp.amass) * l;
    if (!comp.damp.empty()) c += l.transpose() * to_eigen(comp.damp) * l;
    if (!comp.stiff.empty()) k += l.transpose() * to_eigen(comp.stiff) * l;
  };
  for (int car = 0; car < cars; ++car) {
    const int y = per_car * car, psi = y + 1;
    Eigen::MatrixXd lb = Eigen::MatrixXd::Zero(2, n);
    lb(0, y) = 1;
    lb(1, psi) = 1;
    add(body, lb);
    for (int t = 0; t < 2; ++t) {
      const double arm = t == 0 ? 41.5 : -41.5;
      Eigen::MatrixXd lt = Eigen::MatrixXd::Zero(8, n);
      for (int f = 0; f < 6; ++f) lt(f, y + 2 + 6 * t + f) = 1;  // u1..u6 free
      lt(6, y) = 1;                                              // u7 = y + arm psi
      lt(6, psi) = arm;
      lt(7, psi) = 1;  // u8 = psi
      add(truck, lt);
    }
    if (car + 1 < cars) {
      const int y2 = y + per_car, psi2 = y2 + 1;
      Eigen::MatrixXd lc = Eigen::MatrixXd::Zero(4, n);
      lc(0, y) = 1;  // rear end of this car
      lc(0, psi) = -50;
      lc(1, psi) = 1;
      lc(2, y2) = 1;  // front end of the next
      lc(2, psi2) = 50;
      lc(3, psi2) = 1;
      add(coupler, lc);
    }
  }
  // x' = S x with x = [q ; q'] (M is non-singular: every independent coordinate has mass).
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  const Eigen::MatrixXd minv = m.inverse();
  s.topRightCorner(n, n).setIdentity();
  s.bottomLeftCorner(n, n) = -minv * k;
  s.bottomRightCorner(n, n) = -minv * c;
  Eigen::EigenSolver<Eigen::MatrixXd> es(s, false);
  std::vector<cdouble> roots(es.eigenvalues().data(), es.eigenvalues().data() + 2 * n);
  return roots;
}

// The components of a deck and the in-process synthesis (the same steps as `dynalist run`).
struct InProcess {
  std::vector<deck::Component> components;
  numeric::SynthesisResult synthesis;
};

InProcess run_in_process(const std::filesystem::path& deck) {
  diag::Sink sink;
  const deck::Run run = deck::read_deck_file(deck.string(), {}, sink);
  InProcess out;
  std::vector<numeric::ComponentData> file, edited;
  for (const auto& step : run.steps) {
    if (auto* s1 = std::get_if<deck::Segment1>(&step.body)) {
      out.components.push_back(s1->component);
      file.push_back(numeric::compute_component_modes(s1->component).value());
    } else if (auto* s2 = std::get_if<deck::Segment2>(&step.body)) {
      edited = numeric::edit_modes(file, *s2).value();
    } else if (auto* s3 = std::get_if<deck::Segment3>(&step.body)) {
      out.synthesis = numeric::synthesize(edited, *s3).value();
    }
  }
  return out;
}

TEST(TrainDeck, OneCarWithSixModesIsTable9) {
  TempDir dir("train-1");
  auto result = run_deck(dir, make_train(dir, 1, 6));
  ASSERT_EQ(result.status, 0) << result.err;
  std::string block;
  for (const auto& l : eigenvalue_lines(result.out)) block += l + "\n";
  EXPECT_EQ(block, read_text(source_dir() / "golden" / "tvs14-table9-eigenvalues.lst"));
}

TEST(TrainDeck, RootCountIsFourPerCarPlusTheKeptTruckModes) {
  TempDir dir("train-count");
  for (auto [cars, keep] : {std::pair{3, 6}, std::pair{2, 12}}) {
    auto result = run_deck(dir, make_train(dir, cars, keep));
    ASSERT_EQ(result.status, 0) << result.err;
    const auto block = eigenvalue_lines(result.out);
    ASSERT_FALSE(block.empty()) << "no EIGENVALUES block";
    EXPECT_EQ(static_cast<int>(block.size()) - 1, 4 * cars + 2 * cars * keep)
        << cars << " cars, " << keep << " modes kept";
  }
}

// METHOD.md's exactness property on a deck with couplers: every truck mode kept, the
// synthesized roots are the directly coupled train's.
TEST(TrainDeck, TwoCarsWithEveryModeKeptAreTheDirectlyCoupledTrain) {
  TempDir dir("train-2");
  const auto deck = make_train(dir, 2, 12);
  const InProcess in = run_in_process(deck);
  ASSERT_EQ(in.components.size(), 3u);
  std::vector<cdouble> synthesized;
  for (const auto& r : in.synthesis.roots) synthesized.push_back(r.lambda);
  EXPECT_EQ(in.synthesis.system_size, 56);
  EXPECT_TRUE(in.synthesis.real_form);
  const auto direct =
      directly_coupled_train(2, in.components[0], in.components[1], in.components[2]);
  ASSERT_EQ(synthesized.size(), direct.size());
  EXPECT_LT(root_set_distance(synthesized, direct), 1e-9);
  EXPECT_LT(root_set_distance(direct, synthesized), 1e-9);

  // The couplers matter: the train's roots are not those of two separate cars.
  const auto separate =
      directly_coupled_train(1, in.components[0], in.components[1], in.components[2]);
  std::vector<cdouble> twice = separate;
  twice.insert(twice.end(), separate.begin(), separate.end());
  EXPECT_GT(root_set_distance(direct, twice), 1e-4);

  // And the listing prints the same roots (to its seven digits).
  auto result = run_deck(dir, deck);
  ASSERT_EQ(result.status, 0) << result.err;
  const auto printed = parse_roots(eigenvalue_lines(result.out));
  EXPECT_LT(root_set_distance(printed, direct), 1e-6);
}

}  // namespace
}  // namespace dynalist::testing

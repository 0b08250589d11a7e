// The decks of legacy/ read without errors, and the TVS deck holds exactly the matrices
// of the report's Tables 2-7 (as transcribed in tvs14.json).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <variant>

#include "deck/read.hpp"

namespace dynalist::deck {
namespace {

const std::string kLegacy = DYNALIST_SOURCE_DIR "/legacy/";

deck::Run read_clean(const std::string& name) {
  diag::Sink sink;
  deck::Run run = read_deck_file(kLegacy + name, {}, sink);
  for (const auto& d : sink.all()) EXPECT_EQ(d.severity, diag::Severity::note) << diag::format(d);
  return run;
}

void expect_matrix(const Matrix& m, const nlohmann::json& rows, const std::string& what) {
  ASSERT_EQ(m.rows, static_cast<int>(rows.size())) << what;
  for (int i = 0; i < m.rows; ++i) {
    ASSERT_EQ(m.cols, static_cast<int>(rows[static_cast<std::size_t>(i)].size())) << what;
    for (int j = 0; j < m.cols; ++j)
      EXPECT_EQ(m(i, j),
                rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>())
          << what << "(" << i + 1 << "," << j + 1 << ")";
  }
}

TEST(LegacyDecks, AllReadWithoutErrors) {
  for (const char* name :
       {"table8-two-axle.deck", "tvs14.deck", "fig1-two-mass.deck", "fig3-three-body.deck"}) {
    SCOPED_TRACE(name);
    deck::Run run = read_clean(name);
    ASSERT_FALSE(run.steps.empty());
    EXPECT_EQ(run.steps.back().ntype(), 4);
  }
}

TEST(LegacyDecks, Tvs14MatchesTables2To7) {
  // A copy of shared/reference/tvs14.json, the transcription of the report's tables.
  std::ifstream in(DYNALIST_SOURCE_DIR "/tests/data/reference/tvs14.json");
  ASSERT_TRUE(in) << "tests/data/reference/tvs14.json missing";
  const nlohmann::json t = nlohmann::json::parse(in);
  deck::Run run = read_clean("tvs14.deck");
  ASSERT_EQ(run.steps.size(), 5u);
  const Component& truck = std::get<Segment1>(run.steps[0].body).component;
  const auto& tj = t["truck_component"];
  EXPECT_EQ(truck.nj, 8);
  EXPECT_EQ(truck.ncon, 2);
  EXPECT_EQ(truck.nrigs, 0);
  EXPECT_EQ(truck.nfree, 6);
  EXPECT_EQ(truck.isymk, 1);
  expect_matrix(truck.amass, tj["table2_mass"], "AMASS");
  expect_matrix(truck.damp, tj["table3_damping"], "DAMP");
  expect_matrix(truck.stiff, tj["table4_stiffness"], "STIFF");
  expect_matrix(truck.phi, tj["table5_phi"], "PHI");
  EXPECT_EQ(truck.damp(2, 6), -1550.0);
  EXPECT_EQ(truck.damp(6, 2), -1550.0);
  EXPECT_EQ(truck.ncorcn, tj["free_coordinates"].get<std::vector<int>>());
  const Component& body = std::get<Segment1>(run.steps[1].body).component;
  expect_matrix(body.amass, t["body_component"]["table6_mass"], "body AMASS");
  expect_matrix(body.phi, t["body_component"]["phi"], "body PHI");
  EXPECT_EQ(std::get<Segment1>(run.steps[1].body).newtap, 1);
  const Segment2& edit = std::get<Segment2>(run.steps[2].body);
  EXPECT_EQ(edit.nmode2, t["segment2_for_table9"]["nmode2"].get<std::vector<int>>());
  EXPECT_EQ(edit.modes[0], t["segment2_for_table9"]["modes_component_1"].get<std::vector<int>>());
  const Segment3& syn = std::get<Segment3>(run.steps[3].body);
  EXPECT_EQ(syn.ncomp, 3);
  EXPECT_EQ(syn.nrowg, 4);
  EXPECT_EQ(syn.prenam, t["table7"]["prenam"].get<std::vector<double>>());
  expect_matrix(syn.g, t["table7"]["G"], "G");
  EXPECT_EQ(syn.iarang, t["table7"]["iarang"].get<std::vector<int>>());
}

TEST(LegacyDecks, Fig1MirrorsTheUpperTriangles) {
  deck::Run run = read_clean("fig1-two-mass.deck");
  const Component& c = std::get<Segment1>(run.steps[0].body).component;
  EXPECT_EQ(c.isymc, 0);
  EXPECT_EQ(c.damp(1, 0), -5.0);
  EXPECT_EQ(c.damp(0, 1), -5.0);
  EXPECT_EQ(c.stiff(1, 0), -1000.0);
  EXPECT_EQ(c.stiff(1, 1), 1000.0);
  const Segment3& syn = std::get<Segment3>(run.steps[3].body);
  ASSERT_EQ(syn.g.cols, 3);
  EXPECT_EQ(syn.g(0, 0), 0.0);
  EXPECT_EQ(syn.g(0, 1), 1.0);
  EXPECT_EQ(syn.g(0, 2), -1.0);
  EXPECT_EQ(syn.iarang, (std::vector<int>{1, 3, 2}));
}

TEST(LegacyDecks, Fig3SameComponentsAsFig1) {
  deck::Run fig1 = read_clean("fig1-two-mass.deck");
  deck::Run fig3 = read_clean("fig3-three-body.deck");
  const Component& a = std::get<Segment1>(fig1.steps[0].body).component;
  const Component& b = std::get<Segment1>(fig3.steps[0].body).component;
  EXPECT_EQ(a.amass, b.amass);
  EXPECT_EQ(a.damp, b.damp);  // upper triangle mirrored == full matrix punched
  EXPECT_EQ(a.stiff, b.stiff);
  const Segment3& syn = std::get<Segment3>(fig3.steps[3].body);
  const double g[2][5] = {{0, 1, -1, 0, 0}, {0, 0, 1, 0, -1}};
  ASSERT_EQ(syn.g.cols, 5);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_EQ(syn.g(i, j), g[i][j]);
  EXPECT_EQ(syn.iarang, (std::vector<int>{1, 4, 2, 3, 5}));
}

}  // namespace
}  // namespace dynalist::deck

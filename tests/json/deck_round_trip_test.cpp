// deck -> JSON -> deck -> JSON with the parsing engineer's deck reader: the model survives,
// and the written deck is a fixed point (writing what it reads gives the same bytes).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "deck/read.hpp"
#include "json/model_json.hpp"
#include "model_fixtures.hpp"

namespace dynalist::json {
namespace {

namespace fs = std::filesystem;

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

deck::Run read_deck_text(const std::string& name, const std::string& text) {
  diag::Sink sink;
  try {
    return deck::read_deck(name, text, card::ReadOptions{}, sink);
  } catch (const diag::InputError&) {
    std::ostringstream msg;
    diag::print(msg, sink.all());
    ADD_FAILURE() << name << " does not read:\n" << msg.str() << text;
    throw;
  }
}

// Card numbers are provenance (where a value was in the source deck): a regenerated deck
// lays its cards out its own way, so they are compared apart from the model.
nlohmann::json without_card_numbers(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  for (auto& c : j["job"]["control_cards"]) c.erase("card");
  if (j["job"]["job_card"].is_object()) j["job"]["job_card"].erase("card");
  j["job"].erase("title_card");
  for (auto& s : j["steps"]) s.erase("cards");
  return j;
}

void check_round_trip(const std::string& name, const std::string& deck_text) {
  SCOPED_TRACE(name);
  const std::string json1 = run_to_json(read_deck_text(name, deck_text));
  diag::Sink sink;
  const std::string deck2 = run_to_deck(run_from_json(name + ".json", json1, sink));
  const std::string json2 = run_to_json(read_deck_text(name + " (rewritten)", deck2));
  EXPECT_EQ(without_card_numbers(json1), without_card_numbers(json2)) << deck2;
  // Second cycle: identical bytes, card numbers included.
  const std::string deck3 = run_to_deck(run_from_json(name + ".json", json2, sink));
  EXPECT_EQ(deck3, deck2);
  EXPECT_EQ(run_to_json(read_deck_text(name + " (rewritten twice)", deck3)), json2);
}

TEST(DeckRoundTrip, ReportTable8Deck) {
  const fs::path deck = fs::path(DYNALIST_SOURCE_DIR) / "tests/data/json/table8-two-axle.deck";
  check_round_trip("table8-two-axle.deck", file_text(deck));
}

TEST(DeckRoundTrip, ReadingTheWrittenTable8DeckGivesTheModel) {
  const deck::Run expected = testing::table8_run();
  const deck::Run back = read_deck_text("written", run_to_deck(expected));
  EXPECT_EQ(without_card_numbers(run_to_json(back)), without_card_numbers(run_to_json(expected)));
}

TEST(DeckRoundTrip, EveryLegacyDeck) {
  const fs::path dir = fs::path(DYNALIST_SOURCE_DIR) / "legacy";
  int decks = 0;
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".deck") continue;
      ++decks;
      check_round_trip(e.path().filename().string(), file_text(e.path()));
    }
  }
  if (decks == 0) GTEST_SKIP() << "no decks in legacy/ yet";
}

TEST(DeckRoundTrip, RandomValuesReadBackBitForBit) {
  deck::Run run = testing::table8_run();
  auto& c = std::get<deck::Segment1>(run.steps[0].body).component;
  std::mt19937_64 rng(11);
  for (auto* m : {&c.amass, &c.damp, &c.stiff}) {
    for (auto& v : m->data) {
      v = rng() % 3 == 0 ? 0.0 : std::uniform_real_distribution<double>(-1e7, 1e7)(rng);
      if (rng() % 4 == 0) v *= 1e-30;
    }
  }
  const deck::Run back = read_deck_text("random", run_to_deck(run));
  const auto& c2 = std::get<deck::Segment1>(back.steps[0].body).component;
  EXPECT_EQ(c2.amass, c.amass);
  EXPECT_EQ(c2.damp, c.damp);
  EXPECT_EQ(c2.stiff, c.stiff);
}

}  // namespace
}  // namespace dynalist::json

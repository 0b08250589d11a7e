// Robustness: the Table 8 deck with random bytes changed, cards dropped or duplicated
// (fixed seed) must give a Run or an InputError, never a crash or another exception.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "deck/read.hpp"

namespace dynalist::deck {
namespace {

TEST(Mutations, NeverCrash) {
  std::ifstream in(DYNALIST_SOURCE_DIR "/legacy/table8-two-axle.deck", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string original = ss.str();
  const std::string alphabet = " $=,()*.+-0123456789EAGNJPSTX\n\t#%<&";
  std::mt19937 rng(1974);
  int accepted = 0, refused = 0;
  for (int round = 0; round < 1500; ++round) {
    std::string deck = original;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % deck.size();
      switch (rng() % 4) {
        case 0:
          deck[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          deck.erase(at, 1 + rng() % 40);
          break;
        case 2:
          deck.insert(at, deck.substr(rng() % deck.size(), 1 + rng() % 60));
          break;
        default:
          deck.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
      }
      if (deck.empty()) deck.push_back(' ');
    }
    diag::Sink sink;
    card::ReadOptions options;
    options.expand_tabs = round % 2 == 0;
    try {
      (void)read_deck("m.deck", deck, options, sink);
      ++accepted;
    } catch (const diag::InputError&) {
      ++refused;
      EXPECT_TRUE(sink.has_errors());
    }
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace dynalist::deck

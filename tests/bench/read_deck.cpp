// Benchmark: deck::read_deck on a generated deck of up to 100,000 cards (target < 1 s),
// at three sizes so that Google Benchmark can check that reading is linear in the deck.
// The deck is one $COMPO with NJ=1000 whose STIFF columns are punched in full, 8 values
// a card, the way a large archival deck would be (with a field length, CM, to hold it).
#include <benchmark/benchmark.h>

#include <iostream>
#include <string>

#include "deck/read.hpp"

namespace {

std::string make_deck(int cards) {
  const int nj = 1000;
  const int per_card = 8;
  const int cards_per_column = nj / per_card;
  std::string deck = "JOB,CM77777777,T300,P2.\n7/8/9\n BENCHMARK DECK\n";
  deck += " $START NTYPE=1,NEWTAP=0,$\n $COMPO\n COMNAM=1.00,NJ=1000,NCON=0,NRIGS=0,NFREE=1,\n";
  deck += " NCORCN(1)=1,PHI(1,1)=1,AMASS(1,1)=60.,\n";
  int made = 7;
  const int columns = std::min(nj, (cards - 10) / cards_per_column);
  for (int j = 1; j <= columns; ++j) {
    for (int k = 0; k < cards_per_column; ++k) {
      std::string card = " ";
      if (k == 0) card += "STIFF(1," + std::to_string(j) + ")=";
      for (int v = 0; v < per_card; ++v) {
        card += std::to_string(j % 7 + 1) + "." + std::to_string(v) + "E5,";
      }
      deck += card + "\n";
      ++made;
    }
  }
  while (made < cards - 3) {  // pad with blank cards to the exact count
    deck += "\n";
    ++made;
  }
  deck += " $END\n $START NTYPE=4,$END\n6/7/8/9\n";
  return deck;
}

void BM_ReadDeck(benchmark::State& state) {
  const int cards = static_cast<int>(state.range(0));
  const std::string deck = make_deck(cards);
  for (auto _ : state) {
    dynalist::diag::Sink sink;
    try {
      dynalist::deck::Run run = dynalist::deck::read_deck("bench.deck", deck, {}, sink);
      benchmark::DoNotOptimize(run);
    } catch (const dynalist::diag::InputError& e) {
      dynalist::diag::print(std::cerr, sink.all());
      state.SkipWithError(e.what());
      break;
    }
  }
  state.SetComplexityN(cards);
  state.counters["cards/s"] =
      benchmark::Counter(static_cast<double>(cards), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_ReadDeck)
    ->Arg(25000)
    ->Arg(50000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();

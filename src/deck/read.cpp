// read_deck_file / read_deck_into: card reader -> NAMELIST grammar -> deck builder.
#include "deck/read.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "card/reporter.hpp"
#include "deck/build.hpp"
#include "deck/job_deck.hpp"
#include "namelist/parse.hpp"

namespace dynalist::deck {

void read_deck_into(Run& run, const std::string& path, std::string_view bytes,
                    const card::ReadOptions& options, diag::Sink& sink) {
  const card::CardDeck cards = card::read_cards(path, bytes, options, sink);
  card::Reporter report(sink, &cards);
  run.source_file = path;
  run.job = build_job_deck(cards, report);
  const namelist::Input input = namelist::parse(cards, report);
  build_steps(input, report, run);
}

Run read_deck(const std::string& path, std::string_view bytes, const card::ReadOptions& options,
              diag::Sink& sink) {
  Run run;
  read_deck_into(run, path, bytes, options, sink);
  sink.throw_if_errors();
  return run;
}

Run read_deck_file(const std::string& path, const card::ReadOptions& options, diag::Sink& sink) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.error({path, 0, 0, {}}, std::string("cannot open the deck file: ") + std::strerror(errno));
    sink.throw_if_errors();
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) {
    sink.error({path, 0, 0, {}}, "cannot read the deck file");
    sink.throw_if_errors();
  }
  return read_deck(path, bytes.str(), options, sink);
}

}  // namespace dynalist::deck

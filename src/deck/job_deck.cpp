// The job deck's control cards: the job card's name, CM, T and P, the other cards kept.
#include "deck/job_deck.hpp"

#include <array>

namespace dynalist::deck {

namespace {

constexpr std::array<std::string_view, 40> kKnownVerbs = {
    "$SEQUENCE", "$CHARGE", "JOB",     "ATTACH",  "SET",     "LOAD",    "NOGO",     "TEMP",
    "REWIND",    "RFL",     "MAP",     "LGO",     "EXIT",    "COPYBF",  "COPYSBF",  "COPYCF",
    "COPY",      "RETURN",  "REQUEST", "CATALOG", "PURGE",   "EXTEND",  "EXECUTE",  "FTN",
    "RUN",       "LDSET",   "REDUCE",  "MODE",    "COMMENT", "DAYFILE", "UNLOAD",   "SKIPF",
    "SKIPR",     "SETTL",   "SETCORE", "ACCOUNT", "USER",    "CHARGE",  "SEQUENCE", "LIBRARY"};

bool is_letter(char c) {
  return c >= 'A' && c <= 'Z';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

std::string_view verb_of(std::string_view text) {
  std::size_t q = 0;
  if (q < text.size() && text[q] == '$') ++q;
  while (q < text.size() && (is_letter(text[q]) || is_digit(text[q]))) ++q;
  return text.substr(0, q);
}

// JOB,CM250000,T300,P2.  -> fields after the name; CM and T octal.
void parse_job_card(const card::Card& c, std::string_view text, card::Reporter& report,
                    JobDeck& job) {
  JobCard jc;
  jc.card = c.number;
  std::size_t pos = 0;
  auto at = [&](std::size_t p) {
    return diag::SourceRef{report.file(), c.number, static_cast<int>(p) + 1, {}};
  };
  std::size_t q = 0;
  while (q < text.size() && (is_letter(text[q]) || is_digit(text[q]))) ++q;
  jc.name = std::string(text.substr(0, q));
  if (jc.name.empty() || jc.name.size() > 7 || !is_letter(jc.name[0]))
    report.warning(
        at(0), "job name '" + jc.name + "' is not 1-7 letters and digits starting with a letter");
  pos = q;
  while (pos < text.size() && text[pos] != '.' && text[pos] != ')') {
    if (text[pos] == ',' || text[pos] == '(' || text[pos] == ' ') {
      ++pos;
      continue;
    }
    std::size_t end = pos;
    while (end < text.size() && text[end] != ',' && text[end] != '.' && text[end] != ')') ++end;
    const std::string_view field = card::trim_right(text.substr(pos, end - pos));
    auto number = [&](std::size_t skip, int base, long long& out) {
      const std::string_view digits = field.substr(skip);
      if (digits.empty()) return false;
      long long v = 0;
      for (char ch : digits) {
        if (!is_digit(ch) || ch - '0' >= base || v > (1LL << 40)) return false;
        v = v * base + (ch - '0');
      }
      out = v;
      return true;
    };
    long long v = 0;
    if (field.substr(0, 2) == "CM") {
      if (number(2, 8, v))
        jc.cm_words = v;
      else
        report.error(at(pos), "job card field '" + std::string(field) +
                                  "': CM is the field length in octal words (digits 0-7)");
    } else if (field.substr(0, 1) == "T") {
      if (number(1, 8, v))
        jc.time_limit_seconds = v;
      else
        report.error(at(pos), "job card field '" + std::string(field) +
                                  "': T is the time limit in octal seconds (digits 0-7)");
    } else if (field.substr(0, 1) == "P") {
      if (number(1, 8, v))
        jc.priority = static_cast<int>(v);
      else
        report.error(at(pos), "job card field '" + std::string(field) +
                                  "': P is the priority (an octal digit)");
    } else {
      report.warning(at(pos), "job card field '" + std::string(field) +
                                  "' is not CM, T or P; kept, not interpreted");
    }
    pos = end;
  }
  job.job = jc;
}

}  // namespace

bool is_known_control_verb(std::string_view verb) {
  for (auto k : kKnownVerbs)
    if (k == verb) return true;
  return false;
}

JobDeck build_job_deck(const card::CardDeck& deck, card::Reporter& report) {
  JobDeck job;
  job.had_separators = deck.had_separators;
  job.had_end_of_information = deck.had_end_of_information;
  for (const card::Card* c : deck.control_cards()) {
    const std::string text(card::trim_right(c->image));
    job.control_cards.push_back({c->number, text});
    if (text.empty()) continue;
    const std::string_view verb = verb_of(text);
    // The job card is the first control card that is not a $-statement of the site
    // ($SEQUENCE, $CHARGE precede it at CDC Waltham); its verb is the job's name.
    if (!job.job && !text.empty() && text[0] != '$') {
      parse_job_card(*c, text, report, job);
      continue;
    }
    if (!is_known_control_verb(verb)) {
      report.warning({report.file(), c->number, 1, {}},
                     "unknown control card '" + std::string(verb.empty() ? text : verb) +
                         "'; kept in the dayfile, not interpreted");
    }
  }
  return job;
}

}  // namespace dynalist::deck

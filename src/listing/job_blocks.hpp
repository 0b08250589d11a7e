// The listing around the report's tables: the job banner, the card echo, the error
// block and the dayfile. Their wording is the project's (LISTING.md leaves it free);
// they follow the same CDC conventions. Everything that would vary from run to run
// (date, CPU time) is passed in by the caller, so a listing is reproducible from its
// inputs; docs/listing.md gives the one line a regression test must mask.
#pragma once

#include <string>
#include <vector>

#include "deck/model.hpp"
#include "diag/diagnostic.hpp"
#include "listing/printer.hpp"

namespace dynalist::listing {

// First page: program name, version and date as given, then the run's title card.
void print_banner(Printer& p, const std::string& title, const std::string& version,
                  const std::string& date);

// The deck as read: (1X,I5,2X,80A1) card number and the card's 80 columns, under a
// column ruler. Columns beyond 80 are not echoed (a note line says how many there were).
void print_deck_echo(Printer& p, const std::vector<std::string>& card_images);

// "JOB STOPPED AT CARD n" and the reason (upper case, wrapped); card <= 0: not known.
void print_error_block(Printer& p, int card, std::string why);

// The form of the job's input: the error block names a card of a deck, a value of a model.
enum class InputForm { deck, json };

// The error block at `where`. A deck: as above, by card. A JSON model has no cards: the block
// names the JSON pointer of the value at fault and the model file, e.g.
//     JOB STOPPED AT JSON VALUE /steps/2/component/nj
//     MODEL   /jobs/tvs14.json
//     REASON  ...
// or "JOB STOPPED IN THE JSON MODEL (NO VALUE NAMED)" for an error about the file as a whole
// (not valid JSON: the reason then carries the parser's line and column). The pointer and file
// are printed as given (JSON keys are case-sensitive), the reason in capitals.
void print_error_block(Printer& p, InputForm form, const diag::SourceRef& where, std::string why);

// The dayfile: control cards with a time stamp column, the status lines ('\n' separates
// several), the field length, and last the CPU line
//     " 00.00.00.CPU SECONDS" followed by F12.3   e.g. " 00.00.00.CPU SECONDS       0.000"
void print_dayfile(Printer& p, const deck::JobDeck& job, double cpu_seconds, long long cm_words,
                   std::string status);

// The CPU line alone (the form a regression test masks).
std::string dayfile_cpu_line(double cpu_seconds);

}  // namespace dynalist::listing

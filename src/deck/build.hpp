// The deck builder: NAMELIST input (namelist::Input) -> the steps of a deck::Run, with
// DECK.md's semantic rules: $START NTYPE=n followed by its group, dimensions from the
// group's scalars, counts that must agree, limits, and the card and column of every value.
#pragma once

#include <string>

#include "card/reporter.hpp"
#include "deck/model.hpp"
#include "namelist/input.hpp"

namespace dynalist::deck {

// Title and steps of input into run (run.job and run.source_file are left as they are).
void build_steps(const namelist::Input& input, card::Reporter& report, Run& run);

}  // namespace dynalist::deck

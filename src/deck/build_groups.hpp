// One builder per data group (internal to the deck module): each reads its group's values
// and reports every semantic error with the card and column of the item at fault.
#pragma once

#include "card/reporter.hpp"
#include "deck/model.hpp"
#include "namelist/input.hpp"

namespace dynalist::deck::detail {

Component build_component(const namelist::Group& compo, card::Reporter& report, Origins& origins);
Segment2 build_edit(const namelist::Group& editt, card::Reporter& report, Origins& origins);
Segment3 build_synthesis(const namelist::Group& syn, card::Reporter& report, Origins& origins);

}  // namespace dynalist::deck::detail

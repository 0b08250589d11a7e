// One builder per data group (internal to the deck module): each reads its group's values
// and reports every semantic error with the card and column of the item at fault.
#pragma once

#include <optional>

#include "card/reporter.hpp"
#include "deck/group_values.hpp"
#include "deck/model.hpp"
#include "deck/model_rules.hpp"
#include "namelist/input.hpp"

namespace dynalist::deck::detail {

// job_card: the deck's job card, whose CM (if any) bounds the matrices (deck/limits.hpp).
Component build_component(const namelist::Group& compo, card::Reporter& report, Origins& origins,
                          const std::optional<JobCard>& job_card = std::nullopt);
Segment2 build_edit(const namelist::Group& editt, card::Reporter& report, Origins& origins);
Segment3 build_synthesis(const namelist::Group& syn, card::Reporter& report, Origins& origins,
                         const std::optional<JobCard>& job_card = std::nullopt);

// The CM rule of deck/limits.hpp: an error at `where` if `words` exceed the job card's CM.
// True if it fits (or there is no CM).
bool fits_field_length(long long words, const std::string& what, const diag::SourceRef& where,
                       const std::optional<JobCard>& job_card, card::Reporter& report);

// Reports the model rules' faults (deck/model_rules.hpp) at the card and column of their
// variable: an element where it was assigned, a variable where it was (last) given, the
// group's head for the group itself. Clears them; true if there were none.
bool report_faults(rules::Faults& faults, const GroupValues& values, const Origins& origins,
                   card::Reporter& report);

}  // namespace dynalist::deck::detail

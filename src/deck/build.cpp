// Steps: every $START NTYPE=n (1, 2, 3) is followed by its group ($COMPO, $EDITT, $SYN);
// NTYPE=4 stops the run and anything after it is not read.
#include "deck/build.hpp"

#include <array>

#include "deck/build_groups.hpp"
#include "deck/group_values.hpp"

namespace dynalist::deck {

namespace {

constexpr std::array<VarSpec, 2> kStartVars = {{
    {"NTYPE", VarType::integer, 0},
    {"NEWTAP", VarType::integer, 0},
}};

constexpr std::array<const char*, 4> kGroupOfNtype = {"COMPO", "EDITT", "SYN", ""};

void add_cards(Step& step, int first, int last) {
  for (int c = first; c <= last; ++c) step.cards.push_back(c);
}

std::string octal(long long v) {
  std::string out;
  do {
    out.insert(out.begin(), static_cast<char>('0' + (v & 7)));
    v >>= 3;
  } while (v > 0);
  return out;
}

}  // namespace

bool detail::fits_field_length(long long words, const std::string& what,
                               const diag::SourceRef& where, const std::optional<JobCard>& job_card,
                               card::Reporter& report) {
  if (!job_card || !job_card->cm_words || words <= *job_card->cm_words) return true;
  report.error(where, what + " take " + std::to_string(words) +
                          " 60-bit words, more than the field length of the job card (card " +
                          std::to_string(job_card->card) + ": CM" + octal(*job_card->cm_words) +
                          " octal = " + std::to_string(*job_card->cm_words) +
                          " words); raise CM or make the model smaller");
  return false;
}

bool detail::report_faults(rules::Faults& faults, const GroupValues& values, const Origins& origins,
                           card::Reporter& report) {
  for (const rules::Fault& f : faults)
    report.error(f.index > 0 ? origins.of(f.variable, f.index) : values.where(f.variable),
                 f.message);
  const bool none = faults.empty();
  faults.clear();
  return none;
}

void build_steps(const namelist::Input& input, card::Reporter& report, Run& run) {
  run.title = input.title;
  run.title_card = input.title_card;
  const auto& groups = input.groups;
  bool stopped = false;
  std::size_t g = 0;
  while (g < groups.size()) {
    const namelist::Group& start = groups[g];
    if (stopped) {
      report.warning(start.where, "$" + start.name +
                                      " after $START NTYPE=4: the run has "
                                      "stopped; the rest of the deck is not read");
      break;
    }
    if (start.name != "START") {
      report.error(start.where, "$" + start.name +
                                    " without a $START ahead of it (each data "
                                    "group follows its $START NTYPE=...)");
      ++g;
      continue;
    }
    Step step;
    step.where = start.where;
    GroupValues values(start, kStartVars, report, step.origins);
    const std::optional<int> ntype = values.integer("NTYPE");
    const int newtap = values.integer("NEWTAP").value_or(0);
    if (!ntype) {
      report.error(start.where, "$START without NTYPE (NTYPE=1, 2, 3 or 4 selects the segment)");
      ++g;
      continue;
    }
    if (*ntype < 1 || *ntype > 4) {
      report.error(step.origins.of("NTYPE"),
                   "NTYPE=" + std::to_string(*ntype) + ": must be 1, 2, 3 or 4");
      ++g;
      continue;
    }
    if (*ntype == 4) {
      step.body = Stop{};
      add_cards(step, start.first_card, start.last_card);
      run.steps.push_back(std::move(step));
      stopped = true;
      ++g;
      continue;
    }
    const std::string expected = kGroupOfNtype[static_cast<std::size_t>(*ntype - 1)];
    if (g + 1 >= groups.size() || groups[g + 1].name != expected) {
      const bool at_end = g + 1 >= groups.size();
      report.error(at_end ? start.where : groups[g + 1].where,
                   "$START NTYPE=" + std::to_string(*ntype) + " must be followed by $" + expected +
                       (at_end ? ", but the deck ends" : ", not $" + groups[g + 1].name));
      ++g;
      continue;
    }
    const namelist::Group& data = groups[g + 1];
    switch (*ntype) {
      case 1:
        step.body =
            Segment1{newtap, detail::build_component(data, report, step.origins, run.job.job)};
        break;
      case 2:
        step.body = detail::build_edit(data, report, step.origins);
        break;
      default:
        step.body = detail::build_synthesis(data, report, step.origins, run.job.job);
        break;
    }
    add_cards(step, start.first_card, data.last_card);
    run.steps.push_back(std::move(step));
    g += 2;
  }
  if (!stopped) {
    const diag::SourceRef where =
        groups.empty() ? diag::SourceRef{report.file(), 0, 0, {}} : groups.back().where;
    report.warning(where, "the deck has no $START NTYPE=4; the run stops at the end of its input");
  }
}

}  // namespace dynalist::deck

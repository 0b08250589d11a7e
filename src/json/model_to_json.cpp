// run_to_json: the model in the "dynalist-model" schema (docs/json.md), keys in a fixed
// order so that the same model always gives the same bytes.
#include <nlohmann/json.hpp>

#include "json/model_json.hpp"
#include "json/number_text.hpp"
#include "json/pretty_json.hpp"

namespace dynalist::json {

namespace {

using ojson = nlohmann::ordered_json;

template <class T>
ojson rows_of(const deck::Dense<T>& m) {
  ojson rows = ojson::array();
  for (int i = 0; i < m.rows; ++i) {
    ojson row = ojson::array();
    for (int j = 0; j < m.cols; ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

ojson names(const std::vector<double>& v) {
  ojson a = ojson::array();
  for (double x : v) a.push_back(name_text(x));
  return a;
}

ojson job_json(const deck::JobDeck& job, const deck::Run& run) {
  ojson j;
  ojson cards = ojson::array();
  for (const auto& c : job.control_cards)
    cards.push_back(ojson{{"card", c.card}, {"text", c.text}});
  j["control_cards"] = std::move(cards);
  if (job.job) {
    ojson jc;
    jc["name"] = job.job->name;
    jc["cm_words"] = job.job->cm_words ? ojson(*job.job->cm_words) : ojson(nullptr);
    jc["time_limit_seconds"] =
        job.job->time_limit_seconds ? ojson(*job.job->time_limit_seconds) : ojson(nullptr);
    jc["priority"] = job.job->priority ? ojson(*job.job->priority) : ojson(nullptr);
    jc["card"] = job.job->card;
    j["job_card"] = std::move(jc);
  } else {
    j["job_card"] = nullptr;
  }
  j["had_separators"] = job.had_separators;
  j["had_end_of_information"] = job.had_end_of_information;
  j["title_card"] = run.title_card;
  return j;
}

ojson component_json(const deck::Component& c) {
  ojson j;
  j["name"] = name_text(c.comnam);
  j["nj"] = c.nj;
  j["ifout"] = c.ifout;
  j["ncon"] = c.ncon;
  j["nrigs"] = c.nrigs;
  j["nfree"] = c.nfree;
  j["isymc"] = c.isymc;
  j["isymk"] = c.isymk;
  j["mass"] = rows_of(c.amass);
  j["damping"] = rows_of(c.damp);
  j["stiffness"] = rows_of(c.stiff);
  j["phi"] = rows_of(c.phi);
  j["free_coordinates"] = c.ncorcn;
  return j;
}

ojson step_json(const deck::Step& step) {
  ojson j;
  j["ntype"] = step.ntype();
  if (const auto* s1 = std::get_if<deck::Segment1>(&step.body)) {
    j["newtap"] = s1->newtap;
    j["cards"] = step.cards;
    j["component"] = component_json(s1->component);
  } else if (const auto* s2 = std::get_if<deck::Segment2>(&step.body)) {
    j["cards"] = step.cards;
    j["nmode2"] = s2->nmode2;
    j["modes"] = s2->modes;
  } else if (const auto* s3 = std::get_if<deck::Segment3>(&step.body)) {
    j["cards"] = step.cards;
    j["ifout"] = s3->ifout;
    j["ncomp"] = s3->ncomp;
    j["nrowg"] = s3->nrowg;
    j["prenam"] = names(s3->prenam);
    j["constraints"] = rows_of(s3->g);
    j["iarang"] = s3->iarang;
  } else {
    j["cards"] = step.cards;
  }
  return j;
}

}  // namespace

std::string run_to_json(const deck::Run& run) {
  ojson j;
  j["format"] = "dynalist-model";
  j["version"] = 1;
  j["job"] = job_json(run.job, run);
  j["title"] = run.title;
  ojson steps = ojson::array();
  for (const auto& s : run.steps) steps.push_back(step_json(s));
  j["steps"] = std::move(steps);
  return detail::pretty(j);
}

}  // namespace dynalist::json

// Model JSON: round trips and the schema's errors, each naming its JSON path.
#include "json/model_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "model_fixtures.hpp"

namespace dynalist::json {
namespace {

using nlohmann::json;

deck::Run read(const std::string& text, diag::Sink& sink) {
  return run_from_json("model.json", text, sink);
}

// Every error's JSON path, in order.
std::vector<std::string> error_paths(const std::string& text) {
  diag::Sink sink;
  EXPECT_THROW(read(text, sink), diag::InputError);
  std::vector<std::string> paths;
  for (const auto& d : sink.all()) {
    if (d.severity == diag::Severity::error) paths.push_back(d.where.json_path);
  }
  return paths;
}

std::string first_message(const std::string& text) {
  diag::Sink sink;
  EXPECT_THROW(read(text, sink), diag::InputError);
  return sink.all().empty() ? "" : diag::format(sink.all().front());
}

json table8_json() {
  return json::parse(run_to_json(testing::table8_run()));
}

TEST(ModelJson, WritesTheDocumentedShape) {
  const json j = table8_json();
  EXPECT_EQ(j["format"], "dynalist-model");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["job"]["control_cards"][2]["text"], "JOB,CM250000,T300,P6.");
  EXPECT_EQ(j["job"]["job_card"]["cm_words"], 0250000);
  EXPECT_EQ(j["steps"].size(), 5u);
  EXPECT_EQ(j["steps"][0]["ntype"], 1);
  EXPECT_EQ(j["steps"][0]["component"]["name"], "1.00");
  EXPECT_EQ(j["steps"][0]["component"]["stiffness"][0],
            json::parse("[500000.0,-6000000.0,-500000.0,0.0]"));
  EXPECT_EQ(j["steps"][0]["component"]["free_coordinates"], json::parse("[1,2]"));
  EXPECT_EQ(j["steps"][2]["modes"], json::parse("[[1,2,3,4],[]]"));
  EXPECT_EQ(j["steps"][3]["prenam"], json::parse(R"(["1.00","2.00","1.00"])"));
  EXPECT_EQ(j["steps"][3]["constraints"][0][5], -4.0);
  EXPECT_EQ(j["steps"][4], json::parse(R"({"ntype":4,"cards":[]})"));
}

TEST(ModelJson, JsonToRunToJsonIsIdentical) {
  const std::string first = run_to_json(testing::table8_run());
  diag::Sink sink;
  const deck::Run run = read(first, sink);
  EXPECT_EQ(run_to_json(run), first);
  EXPECT_FALSE(sink.has_errors());
  // and the model itself came back
  const auto& truck = std::get<deck::Segment1>(run.steps[0].body).component;
  EXPECT_EQ(truck.stiff,
            std::get<deck::Segment1>(testing::table8_run().steps[0].body).component.stiff);
  EXPECT_EQ(std::get<deck::Segment3>(run.steps[3].body).g,
            std::get<deck::Segment3>(testing::table8_run().steps[3].body).g);
}

TEST(ModelJson, OptionalFieldsTakeTheirDefaults) {
  const std::string text = R"({"format":"dynalist-model","version":1,"title":"T",
    "steps":[{"ntype":1,"component":{"name":"2.00","nj":2,"nrigs":2,
      "mass":[[250,0],[0,2800]],"phi":[[1,0],[0,1]]}},
     {"ntype":2,"modes":[[1,2],[]]},{"ntype":4}]})";
  diag::Sink sink;
  const deck::Run run = read(text, sink);
  ASSERT_EQ(run.steps.size(), 3u);
  const auto& s1 = std::get<deck::Segment1>(run.steps[0].body);
  EXPECT_EQ(s1.newtap, 0);
  EXPECT_EQ(s1.component.ifout, 0);
  EXPECT_EQ(s1.component.isymc, 1);
  EXPECT_EQ(s1.component.ncon, 0);
  EXPECT_EQ(s1.component.damp, deck::Matrix(2, 2));
  EXPECT_EQ(std::get<deck::Segment2>(run.steps[1].body).nmode2, (std::vector<int>{2, 0}));
  EXPECT_FALSE(run.job.had_separators);
  EXPECT_TRUE(run.job.control_cards.empty());
}

TEST(ModelJson, OriginsNameTheJsonPathOfEachElement) {
  diag::Sink sink;
  const deck::Run run = read(run_to_json(testing::table8_run()), sink);
  EXPECT_EQ(run.steps[2].origins.of("MODES", 4, 1).json_path, "/steps/2/modes/0/3");
  EXPECT_EQ(run.steps[2].origins.of("MODES", 4, 1).file, "model.json");
  EXPECT_EQ(run.steps[0].origins.of("STIFF", 2, 1).json_path, "/steps/0/component/stiffness/1/0");
  EXPECT_EQ(run.steps[0].origins.of("NJ").json_path, "/steps/0/component/nj");
  EXPECT_EQ(run.steps[3].origins.of("IARANG", 3).json_path, "/steps/3/iarang/2");
  EXPECT_EQ(run.steps[3].origins.of("G", 1, 6).json_path, "/steps/3/constraints/0/5");
  EXPECT_EQ(run.steps[3].origins.of("PRENAM", 2).json_path, "/steps/3/prenam/1");
  EXPECT_EQ(run.steps[1].where.json_path, "/steps/1");
}

TEST(ModelJsonErrors, MissingRequiredFieldNamesItsPath) {
  json j = table8_json();
  j["steps"][2].erase("modes");
  j["steps"][0]["component"].erase("nj");
  EXPECT_EQ(error_paths(j.dump()),
            (std::vector<std::string>{"/steps/0/component/nj", "/steps/2/modes"}));
  EXPECT_NE(
      first_message(j.dump()).find("model.json:/steps/0/component/nj: error: missing required"),
      std::string::npos)
      << first_message(j.dump());
}

TEST(ModelJsonErrors, WrongTypes) {
  json j = table8_json();
  j["steps"][0]["component"]["nj"] = 4.5;  // a real for an integer
  j["steps"][1]["newtap"] = "yes";
  j["steps"][3]["constraints"][1][2] = true;
  j["title"] = 7;
  EXPECT_EQ(error_paths(j.dump()),
            (std::vector<std::string>{"/title", "/steps/0/component/nj", "/steps/1/newtap",
                                      "/steps/3/constraints/1/2"}));
}

TEST(ModelJsonErrors, MatrixRowsOfTheWrongLength) {
  json j = table8_json();
  j["steps"][0]["component"]["mass"][1].push_back(0.0);
  j["steps"][0]["component"]["phi"].erase(3);
  j["steps"][3]["constraints"][2].erase(0);
  EXPECT_EQ(error_paths(j.dump()),
            (std::vector<std::string>{"/steps/0/component/mass/1", "/steps/0/component/phi",
                                      "/steps/3/constraints/2"}));
}

TEST(ModelJsonErrors, SizesBeyondTheDeckLimitsAreRefusedBeforeAllocating) {
  json j = table8_json();
  j["steps"][0]["component"]["nj"] = 2000000000;
  EXPECT_EQ(error_paths(j.dump()), (std::vector<std::string>{"/steps/0/component/nj"}));
  EXPECT_NE(first_message(j.dump()).find("out of range 1..5000"), std::string::npos);
}

TEST(ModelJsonErrors, CountsThatMustAgree) {
  json j = table8_json();
  j["steps"][0]["component"]["free_coordinates"] = json::parse("[1,1,3]");
  j["steps"][2]["nmode2"] = json::parse("[3,0]");
  j["steps"][3]["iarang"][1] = 1;
  j["steps"][3]["ncomp"] = 2;
  const auto paths = error_paths(j.dump());
  EXPECT_EQ(paths,
            (std::vector<std::string>{"/steps/0/component/free_coordinates",
                                      "/steps/0/component/free_coordinates/1", "/steps/2/nmode2/0",
                                      "/steps/3/ncomp", "/steps/3/iarang/1"}));
}

TEST(ModelJsonErrors, UnknownKeysAndFormat) {
  json j = table8_json();
  j["steps"][0]["component"]["stifness"] = json::array();
  EXPECT_EQ(error_paths(j.dump()), (std::vector<std::string>{"/steps/0/component/stifness"}));
  json k = table8_json();
  k["format"] = "vehicle";
  EXPECT_EQ(error_paths(k.dump()), (std::vector<std::string>{"/format"}));
  json v = table8_json();
  v["version"] = 2;
  EXPECT_NE(first_message(v.dump()).find("newer"), std::string::npos);
}

TEST(ModelJsonErrors, AsymmetricMatrixWithIsym0) {
  json j = table8_json();
  j["steps"][0]["component"]["isymk"] = 0;  // STIFF of Table 8 is not symmetric
  EXPECT_EQ(error_paths(j.dump()), (std::vector<std::string>{"/steps/0/component/stiffness/1/0"}));
}

TEST(ModelJsonErrors, NotJsonAtAll) {
  diag::Sink sink;
  EXPECT_THROW(read("{\"format\": ", sink), diag::InputError);
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.all()[0].message.find("not valid JSON"), std::string::npos);
}

TEST(ModelJson, LowerCaseTitleIsFoldedWithAWarning) {
  json j = table8_json();
  j["title"] = "two axle test";
  diag::Sink sink;
  const deck::Run run = read(j.dump(), sink);
  EXPECT_EQ(run.title, "TWO AXLE TEST");
  ASSERT_EQ(sink.all().size(), 1u);
  EXPECT_EQ(sink.all()[0].severity, diag::Severity::warning);
}

}  // namespace
}  // namespace dynalist::json

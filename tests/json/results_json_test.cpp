#include "json/results_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

namespace dynalist::json {
namespace {

numeric::SynthesisResult sample() {
  numeric::SynthesisResult r;
  r.real_form = true;
  r.system_size = 16;
  r.independent_nonfree = 2;
  r.instance_names = {1.0, 2.0, 1.0};
  r.instance_nj = {8, 2, 8};
  numeric::Root a;
  a.lambda = {-52.579332, -68.707127};
  a.eigenvector.assign(18, {0.0, 0.0});
  a.eigenvector[12] = {1.0, 0.0};
  a.dominant = 12;  // rear truck (instance 3), its coordinate 3
  a.residual = 1e-15;
  numeric::Root zero;  // a rigid-body root
  zero.eigenvector.assign(18, {0.0, 0.0});
  zero.eigenvector[8] = {1.0, 0.0};
  zero.dominant = 8;
  r.roots = {a, zero};
  return r;
}

TEST(ResultsJson, RootsWithBothDampingConventionsAndTheDominantCoordinate) {
  const auto j = nlohmann::json::parse(results_to_json({sample()}));
  EXPECT_EQ(j["format"], "dynalist-results");
  ASSERT_EQ(j["syntheses"].size(), 1u);
  const auto& s = j["syntheses"][0];
  EXPECT_EQ(s["real_form"], true);
  EXPECT_EQ(s["system_size"], 16);
  const auto& r = s["roots"][0];
  EXPECT_EQ(r["real"], -52.579332);
  EXPECT_EQ(r["imag"], -68.707127);
  EXPECT_DOUBLE_EQ(r["frequency_hz"].get<double>(), 68.707127 / (2 * std::numbers::pi));
  EXPECT_DOUBLE_EQ(r["damping_ratio_report"].get<double>(), -52.579332 / 68.707127);
  EXPECT_DOUBLE_EQ(r["damping_ratio"].get<double>(), 52.579332 / std::hypot(52.579332, 68.707127));
  EXPECT_EQ(
      r["dominant_coordinate"],
      nlohmann::json::parse(R"({"index":13,"instance":3,"component":"1.00","coordinate":3})"));
  EXPECT_EQ(r["eigenvector"].size(), 18u);
  EXPECT_EQ(r["eigenvector"][12], nlohmann::json::parse("[1.0, 0.0]"));
  const auto& z = s["roots"][1];
  EXPECT_TRUE(z["damping_ratio_report"].is_null());  // imag == 0
  EXPECT_TRUE(z["damping_ratio"].is_null());         // lambda == 0
  EXPECT_EQ(z["frequency_hz"], 0.0);
  EXPECT_EQ(z["dominant_coordinate"]["instance"], 2);
  EXPECT_EQ(z["dominant_coordinate"]["component"], "2.00");
  EXPECT_EQ(z["dominant_coordinate"]["coordinate"], 1);
}

TEST(ResultsJson, NoSyntheses) {
  const auto j = nlohmann::json::parse(results_to_json({}));
  EXPECT_TRUE(j["syntheses"].empty());
}

}  // namespace
}  // namespace dynalist::json

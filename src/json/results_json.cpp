// Segment 3's results as the JSON of `dynalist run --json`.
#include "json/results_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "json/number_text.hpp"
#include "json/pretty_json.hpp"

namespace dynalist::json {

namespace {

using ojson = nlohmann::ordered_json;

// Which instance, and which coordinate of it, a 1-based system coordinate is.
ojson dominant_json(const numeric::SynthesisResult& r, int dominant) {
  ojson d;
  d["index"] = dominant + 1;
  int first = 0;
  for (std::size_t k = 0; k < r.instance_nj.size(); ++k) {
    if (dominant < first + r.instance_nj[k]) {
      d["instance"] = k + 1;
      d["component"] =
          k < r.instance_names.size() ? ojson(name_text(r.instance_names[k])) : ojson();
      d["coordinate"] = dominant - first + 1;
      return d;
    }
    first += r.instance_nj[k];
  }
  d["instance"] = nullptr;  // instance sizes not filled in: only the index is known
  d["component"] = nullptr;
  d["coordinate"] = nullptr;
  return d;
}

ojson number_or_null(double v) {
  return std::isfinite(v) ? ojson(v) : ojson(nullptr);
}

ojson root_json(const numeric::SynthesisResult& r, const numeric::Root& root) {
  const double re = root.lambda.real();
  const double im = root.lambda.imag();
  const double modulus = std::abs(root.lambda);
  ojson j;
  j["real"] = re;
  j["imag"] = im;
  j["frequency_hz"] = std::fabs(im) / (2.0 * std::numbers::pi);
  j["damping_ratio_report"] = im == 0.0 ? ojson(nullptr) : number_or_null(re / std::fabs(im));
  j["damping_ratio"] = modulus == 0.0 ? ojson(nullptr) : number_or_null(-re / modulus);
  j["dominant_coordinate"] = dominant_json(r, root.dominant);
  j["residual"] = number_or_null(root.residual);
  ojson v = ojson::array();
  for (const auto& z : root.eigenvector) v.push_back(ojson::array({z.real(), z.imag()}));
  j["eigenvector"] = std::move(v);
  return j;
}

}  // namespace

std::string results_to_json(const std::vector<numeric::SynthesisResult>& results) {
  ojson syntheses = ojson::array();
  for (const auto& r : results) {
    ojson s;
    ojson roots = ojson::array();
    for (const auto& root : r.roots) roots.push_back(root_json(r, root));
    s["roots"] = std::move(roots);
    s["real_form"] = r.real_form;
    s["system_size"] = r.system_size;
    s["independent_nonfree"] = r.independent_nonfree;
    s["dropped_infinite"] = r.dropped_infinite;
    ojson instances = ojson::array();
    for (std::size_t k = 0; k < r.instance_names.size(); ++k) {
      instances.push_back({{"component", name_text(r.instance_names[k])},
                           {"nj", k < r.instance_nj.size() ? ojson(r.instance_nj[k]) : ojson()}});
    }
    s["instances"] = std::move(instances);
    syntheses.push_back(std::move(s));
  }
  ojson doc;
  doc["format"] = "dynalist-results";
  doc["version"] = 1;
  doc["syntheses"] = std::move(syntheses);
  return detail::pretty(doc);
}

}  // namespace dynalist::json

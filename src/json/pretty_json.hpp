// Internal to src/json (includes nlohmann): never include this from another module.
// Pretty printing with 2-space indent in which an array of plain values (a matrix row,
// a mode list, a complex [re, im] pair) stays on one line, so a model file shows its
// matrices row by row instead of one number per line.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace dynalist::json::detail {

std::string pretty(const nlohmann::ordered_json& value);  // ends with a newline

}  // namespace dynalist::json::detail

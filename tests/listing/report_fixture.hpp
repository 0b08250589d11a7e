// The report's data (tvs14.json) as the model types the listing prints, built here in
// the test so that the block tests do not depend on the deck reader.
#pragma once

#include <string>

#include "deck/model.hpp"
#include "numeric/results.hpp"

namespace dynalist::listing::testing {

std::string read_text(const std::string& path);
std::string golden(const std::string& name);  // golden/<name>

deck::Component truck_component();  // Tables 2-5
deck::Component body_component();   // Table 6
deck::Segment3 table7_segment3();   // Table 7
// Table 9's roots in METHOD.md order; root 1 carries the report's eigenvector, the others
// carry none (their eigenvectors are not in the report).
numeric::SynthesisResult table9_result();

}  // namespace dynalist::listing::testing

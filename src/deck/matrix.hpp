// The model's column-major matrix (model/matrix.hpp) under the deck's name, for the code
// that reads, writes and prints decks.
#pragma once

#include "model/matrix.hpp"

namespace dynalist::deck {

using model::Dense;
using model::IntMatrix;
using model::Matrix;

}  // namespace dynalist::deck

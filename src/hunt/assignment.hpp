// The assignment problem (Hungarian algorithm, Kuhn-Munkres with potentials): pair rows with
// columns one-to-one so that the total score is largest. Used to follow modes from one
// speed to the next on their MAC matrix.
#pragma once

#include <vector>

namespace dynalist::hunt {

// score[r][c] for r < rows, c < cols (rectangular allowed). Returns, for every row, its
// column, or -1 when there are more rows than columns and the row is left out.
std::vector<int> max_score_assignment(const std::vector<std::vector<double>>& score);

}  // namespace dynalist::hunt

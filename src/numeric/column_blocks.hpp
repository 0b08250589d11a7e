// The column blocks in which segment 3 forms its eigenvector products (residuals,
// spatial halves), so that no n x n product of a large synthesis is held at once.
//
// Blocks are kBlock columns wide from column 0; a real solver's pair (Re, Im columns j, j+1)
// is never split (the block is one column longer); a last block narrower than half a block is
// merged into the one before; below kReassembleFrom there is one block. Why so: BLAS switches
// to other kernels for thin or oddly aligned products, whose summation order would change the
// last bits of residuals and eigenvectors from those of the whole product; blocks of 64 keep
// the trains' listings byte for byte those of the whole product, with one BLAS thread and
// with two. The residuals take narrower blocks (kResidualBlock): they are formed just after
// the solve, on top of the job's peak (docs/performance.md, section 5).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace dynalist::numeric {

inline constexpr Eigen::Index kBlock = 64;          // columns per block
inline constexpr Eigen::Index kResidualBlock = 32;  // columns per block of the residuals
// From this order on segment 3 hands the pencil to the solver without a copy and assembles it
// again for the residuals; below it a copy is cheaper than a second assembly, and the
// products are formed whole.
inline constexpr Eigen::Index kReassembleFrom = 256;

// [first, last) blocks of n columns, `width` wide; member[j] is +1 for the first column of a
// pair (see RealGeneralizedEigenSolver::pair_member), anything else otherwise.
inline std::vector<std::pair<Eigen::Index, Eigen::Index>> column_blocks(
    const std::vector<int>& member, Eigen::Index n, Eigen::Index width = kBlock) {
  std::vector<std::pair<Eigen::Index, Eigen::Index>> blocks;
  if (n < kReassembleFrom) {
    if (n > 0) blocks.emplace_back(0, n);
    return blocks;
  }
  for (Eigen::Index first = 0; first < n;) {
    Eigen::Index last = n - first < width + width / 2 ? n : first + width;
    if (last < n && member[static_cast<std::size_t>(last - 1)] == 1) ++last;
    blocks.emplace_back(first, last);
    first = last;
  }
  return blocks;
}

}  // namespace dynalist::numeric

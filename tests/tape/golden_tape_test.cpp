// The golden tape directory of tests/tape/golden/, written by make-golden-tapes.py from
// docs/tape.md alone (Python's struct and zlib.crc32): dynalist encodes the same components to
// the same bytes and reads the files back field for field, so tapes written before any change
// of this module stay readable byte for byte.
#include <gtest/gtest.h>

#include "tape/tape_file.hpp"
#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using namespace testing;
namespace fs = std::filesystem;

deck::Matrix matrix(int rows, int cols, std::vector<double> column_major) {
  deck::Matrix m(rows, cols);
  m.data = std::move(column_major);
  return m;
}

// The values of make-golden-tapes.py, spelled again.
numeric::ComponentData two_mass(bool edited) {
  numeric::ComponentData c;
  c.name = 1.0;
  c.nj = 2;
  c.ncon = 1;
  c.nfree = 1;
  c.dropped_infinite = 1;
  c.mass = matrix(2, 2, {10, 0, 0, 0});
  c.damping = matrix(2, 2, {5, -5, -5, 5});
  c.stiffness = matrix(2, 2, {1000, -1000, -1000, 1000});
  c.phi = matrix(2, 2, {0, 1, 1, 0});
  const std::vector<numeric::cdouble> lambda = {{-0.25, -4.5}, {-0.25, 4.5}};
  const std::vector<numeric::cdouble> psi = {{0.5, -0.25}, {1, 0}, {0.5, 0.25}, {1, 0}};
  if (edited) {
    c.eigenvalues = {lambda[1]};
    c.eigenvectors = numeric::ComplexMatrix(2, 1);
    c.eigenvectors.data = {psi[2], psi[3]};
    c.original_mode_numbers = {2};
  } else {
    c.eigenvalues = lambda;
    c.eigenvectors = numeric::ComplexMatrix(2, 2);
    c.eigenvectors.data = psi;
    c.original_mode_numbers = {1, 2};
  }
  return c;
}

numeric::ComponentData rigid_body() {
  numeric::ComponentData c;
  c.name = 2.0;
  c.nj = 1;
  c.nrigs = 1;
  c.mass = matrix(1, 1, {50});
  c.damping = matrix(1, 1, {0});
  c.stiffness = matrix(1, 1, {0});
  c.phi = matrix(1, 1, {1});
  return c;
}

TEST(GoldenTape, ComponentDataFileEncodesToTheGoldenBytes) {
  const Tape t{Kind::component_data, {two_mass(false), rigid_body()}};
  EXPECT_EQ(encode_tape(t), file_bytes(golden_dir() / "component-data.tape"));
}

TEST(GoldenTape, EditedFileEncodesToTheGoldenBytes) {
  const Tape t{Kind::edited, {two_mass(true)}};
  EXPECT_EQ(encode_tape(t), file_bytes(golden_dir() / "edited-component-data.tape"));
}

TEST(GoldenTape, ReadsBackFieldForField) {
  const Tape t = read_tape(golden_dir() / "component-data.tape");
  EXPECT_EQ(t.kind, Kind::component_data);
  ASSERT_EQ(t.components.size(), 2u);
  const auto& c = t.components[0];
  EXPECT_EQ(c.name, 1.0);
  EXPECT_EQ(c.nj, 2);
  EXPECT_EQ(c.dropped_infinite, 1);
  EXPECT_EQ(c.stiffness(0, 1), -1000.0);
  EXPECT_EQ(c.phi(1, 0), 1.0);
  EXPECT_EQ(c.eigenvalues[1], numeric::cdouble(-0.25, 4.5));
  EXPECT_EQ(c.eigenvectors(0, 0), numeric::cdouble(0.5, -0.25));
  EXPECT_EQ(c.original_mode_numbers, (std::vector<int>{1, 2}));
  EXPECT_EQ(t.components[1].nrigs, 1);
  EXPECT_TRUE(t.components[1].eigenvalues.empty());

  const Tape e = read_tape(golden_dir() / "edited-component-data.tape");
  EXPECT_EQ(e.kind, Kind::edited);
  ASSERT_EQ(e.components.size(), 1u);
  EXPECT_EQ(e.components[0].original_mode_numbers, (std::vector<int>{2}));
}

}  // namespace
}  // namespace dynalist::tape

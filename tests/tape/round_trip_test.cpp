#include <gtest/gtest.h>

#include "tape/tape_file.hpp"
#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using namespace testing;

void expect_bitwise_equal(const deck::Matrix& a, const deck::Matrix& b) {
  ASSERT_EQ(a.rows, b.rows);
  ASSERT_EQ(a.cols, b.cols);
  ASSERT_EQ(a.data.size(), b.data.size());
  for (std::size_t i = 0; i < a.data.size(); ++i) EXPECT_TRUE(same_bits(a.data[i], b.data[i])) << i;
}

void expect_bitwise_equal(const numeric::ComponentData& a, const numeric::ComponentData& b) {
  EXPECT_TRUE(same_bits(a.name, b.name));
  EXPECT_EQ(a.nj, b.nj);
  EXPECT_EQ(a.ncon, b.ncon);
  EXPECT_EQ(a.nrigs, b.nrigs);
  EXPECT_EQ(a.nfree, b.nfree);
  EXPECT_EQ(a.dropped_infinite, b.dropped_infinite);
  expect_bitwise_equal(a.mass, b.mass);
  expect_bitwise_equal(a.damping, b.damping);
  expect_bitwise_equal(a.stiffness, b.stiffness);
  expect_bitwise_equal(a.phi, b.phi);
  ASSERT_EQ(a.eigenvalues.size(), b.eigenvalues.size());
  for (std::size_t i = 0; i < a.eigenvalues.size(); ++i) {
    EXPECT_TRUE(same_bits(a.eigenvalues[i].real(), b.eigenvalues[i].real()));
    EXPECT_TRUE(same_bits(a.eigenvalues[i].imag(), b.eigenvalues[i].imag()));
  }
  ASSERT_EQ(a.eigenvectors.rows, b.eigenvectors.rows);
  ASSERT_EQ(a.eigenvectors.cols, b.eigenvectors.cols);
  for (std::size_t i = 0; i < a.eigenvectors.data.size(); ++i) {
    EXPECT_TRUE(same_bits(a.eigenvectors.data[i].real(), b.eigenvectors.data[i].real()));
    EXPECT_TRUE(same_bits(a.eigenvectors.data[i].imag(), b.eigenvectors.data[i].imag()));
  }
  EXPECT_EQ(a.original_mode_numbers, b.original_mode_numbers);
}

TEST(TapeRoundTrip, RandomComponentsComeBackBitForBit) {
  ScratchDir dir;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Kind kind = seed % 2 ? Kind::component_data : Kind::edited;
    const Tape t = random_tape(seed, kind, static_cast<int>(seed % 5));
    const auto file = dir.path() / "t.tape";
    write_tape_file(file, t);
    const Tape back = read_tape(file);
    EXPECT_EQ(back.kind, kind);
    ASSERT_EQ(back.components.size(), t.components.size()) << "seed " << seed;
    for (std::size_t i = 0; i < t.components.size(); ++i) {
      expect_bitwise_equal(t.components[i], back.components[i]);
    }
    EXPECT_EQ(file_bytes(file), encode_tape(t));
  }
}

TEST(TapeRoundTrip, ComponentWithoutModesOrOriginalNumbers) {
  ScratchDir dir;
  numeric::ComponentData body;  // the report's body: NJ=2, NRIGS=2, NFREE=0
  body.name = 2.0;
  body.nj = 2;
  body.nrigs = 2;
  body.mass = deck::Matrix(2, 2);
  body.mass(0, 0) = 250.0;
  body.mass(1, 1) = 2800.0;
  body.damping = deck::Matrix(2, 2);
  body.stiffness = deck::Matrix(2, 2);
  body.phi = deck::Matrix(2, 2);
  body.phi(0, 0) = body.phi(1, 1) = 1.0;
  const auto file = dir.path() / "body.tape";
  write_tape_file(file, Tape{Kind::component_data, {body}});
  const Tape back = read_tape(file);
  ASSERT_EQ(back.components.size(), 1u);
  expect_bitwise_equal(body, back.components[0]);
}

// The byte layout is fixed little-endian whatever the host: check the header's bytes.
TEST(TapeFormat, HeaderBytesAreLittleEndian) {
  const std::string bytes = encode_tape(Tape{Kind::edited, {}});
  // u64 payload length 29 = 13 magic + u32 version + u32 kind + u64 count
  ASSERT_EQ(bytes.size(), 8u + 29u + 4u + 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x1D\0\0\0\0\0\0\0", 8));
  EXPECT_EQ(bytes.substr(8, 13), "DYNALIST-TAPE");
  EXPECT_EQ(bytes.substr(21, 4), std::string("\x01\0\0\0", 4));  // version 1
  EXPECT_EQ(bytes.substr(25, 4), std::string("\x02\0\0\0", 4));  // kind 2 = edited
  EXPECT_EQ(bytes.substr(29, 8), std::string(8, '\0'));          // no components
  EXPECT_EQ(bytes.substr(41, 8), bytes.substr(0, 8));            // trailing length
}

TEST(TapeFormat, DoublesAreLittleEndianIeee) {
  numeric::ComponentData c;
  c.name = 1.0;  // 0x3FF0000000000000
  const std::string bytes = encode_tape(Tape{Kind::component_data, {c}});
  const std::size_t record = 8 + 29 + 12;
  EXPECT_EQ(bytes.substr(record + 8, 8), std::string("\0\0\0\0\0\0\xF0\x3F", 8));
}

TEST(TapeWrite, InconsistentComponentIsRefusedNamingTheRecord) {
  ScratchDir dir;
  Tape t = random_tape(7, Kind::component_data, 2);
  t.components[1].phi = deck::Matrix(1, 1);
  try {
    write_tape_file(dir.path() / "x.tape", t);
    FAIL() << "no error";
  } catch (const TapeError& e) {
    EXPECT_EQ(e.record(), 2);
    EXPECT_NE(std::string(e.what()).find("record 2"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("PHI"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.tape"));
}

}  // namespace
}  // namespace dynalist::tape

#include "tape/dump.hpp"

#include <gtest/gtest.h>

#include "deck/matrix.hpp"

namespace dynalist::tape {
namespace {

Tape two_axle_like() {
  numeric::ComponentData truck;
  truck.name = 1.0;
  truck.nj = 2;
  truck.ncon = 1;
  truck.nfree = 1;
  truck.mass = deck::Matrix(2, 2);
  truck.mass(0, 0) = 60.0;
  truck.damping = deck::Matrix(2, 2);
  truck.stiffness = deck::Matrix(2, 2);
  truck.phi = deck::Matrix(2, 2);
  truck.phi(0, 1) = truck.phi(1, 0) = 1.0;
  truck.eigenvalues = {{-52.579332, -68.707127}, {-52.579332, 68.707127}};
  truck.eigenvectors = numeric::ComplexMatrix(2, 2);
  truck.eigenvectors(0, 0) = {0.5, -0.25};
  truck.original_mode_numbers = {1, 3};
  truck.dropped_infinite = 1;
  return Tape{Kind::edited, {truck}};
}

TEST(TapeDump, ListingShowsHeaderComponentAndModes) {
  const std::string out = dump_listing(two_axle_like());
  EXPECT_EQ(out,
            "1DYNALIST TAPE DUMP\n"
            "0KIND OF TAPE: EDITED COMPONENT DATA FILE, FORMAT VERSION  1\n"
            " THE NUMBER OF COMPONENTS ON THE TAPE =    1\n"
            "0COMPONENT   1.00\n"
            " NJ =    2   NCON =    1   NRIGS =    0   NFREE =    1\n"
            " THE NUMBER OF MODES ON THE TAPE =    2\n"
            " INFINITE EIGENVALUES DROPPED =    1\n"
            "0 MODE  SEG1          REAL     IMAGINARY\n"
            "     1     1 -5.257933E+01 -6.870713E+01\n"
            "     2     3 -5.257933E+01  6.870713E+01\n");
}

TEST(TapeDump, JsonHoldsEveryField) {
  const std::string out = dump_json(two_axle_like());
  for (const char* piece :
       {"\"format\": \"dynalist-tape\"", "\"kind\": \"edited\"", "\"name\": \"1.00\"",
        "\"dropped_infinite\": 1", "[-52.579332, -68.707127]", "\"original_mode_numbers\": [1, 3]",
        "[[0.5, -0.25], [0, 0]]", "[60, 0]"}) {
    EXPECT_NE(out.find(piece), std::string::npos) << piece << "\n" << out;
  }
}

TEST(TapeDump, EmptyTape) {
  EXPECT_EQ(dump_json(Tape{Kind::component_data, {}}),
            "{\n  \"format\": \"dynalist-tape\",\n  \"version\": 1,\n  \"kind\": "
            "\"component-data\",\n  \"components\": []\n}\n");
}

}  // namespace
}  // namespace dynalist::tape

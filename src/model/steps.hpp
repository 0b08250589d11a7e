// The inputs of the three numeric segments: plain structs that the deck builder and the
// JSON reader fill and the numerics read, with no card provenance (deck::Step keeps that).
#pragma once

#include <vector>

#include "model/matrix.hpp"

namespace dynalist::model {

// $COMPO: one component for segment 1. Matrices are NJ x NJ after ISYMC/ISYMK mirroring;
// phi is NJ x (NCON+NRIGS+NFREE). ncorcn holds NFREE 1-based coordinate numbers.
struct Component {
  double comnam = 0.0;
  int nj = 0;
  int ifout = 0;
  int ncon = 0;
  int nrigs = 0;
  int nfree = 0;
  int isymc = 1;
  int isymk = 1;
  Matrix amass, damp, stiff, phi;
  std::vector<int> ncorcn;
};

struct Segment2 {                       // $START NTYPE=2  + $EDITT
  std::vector<int> nmode2;              // one per component on the file
  std::vector<std::vector<int>> modes;  // modes[i]: the NMODE2(i) 1-based modes kept of component i
};

struct Segment3 {  // $START NTYPE=3  + $SYN
  int ifout = 0;
  int ncomp = 0;
  int nrowg = 0;
  std::vector<double> prenam;  // NCOMP component names
  Matrix g;                    // NROWG x (sum of the instances' NJ)
  std::vector<int> iarang;     // 1-based, a permutation of 1..cols(g)
};

}  // namespace dynalist::model

// The blocks the report photographed: segment 1's component input (Tables 2-6),
// segment 3's constraints (Table 7) and the results (Table 9), exactly as
// ../shared/spec/LISTING.md "Blocks" lays them out.
#pragma once

#include "deck/model.hpp"
#include "listing/printer.hpp"
#include "numeric/results.hpp"

namespace dynalist::listing {

// Tables 2-6: header lines, AMASS, DAMP, STIFF, PHI listed by rows, the free coordinates.
void print_component(Printer& p, const deck::Component& c);

// Segment 3's input: its own header lines (print_synthesis_header: NCOMP, NROWG, PRENAM),
// then Table 7.
void print_synthesis_input(Printer& p, const deck::Segment3& s);

// Table 7 alone: G by columns, then IARANG (from "0THE MATRIX OF CONSTRAINTS" on).
void print_constraint_block(Printer& p, const deck::Segment3& s);

// Table 9: the eigenvalues, then each root's transformed eigenvector, in the result's order.
void print_results(Printer& p, const numeric::SynthesisResult& r);

}  // namespace dynalist::listing

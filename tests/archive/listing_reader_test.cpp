// The tolerant listing reader: the program's own listing block by block, the report's
// scanned Table 9, and the scan's ways of spoiling a listing one at a time.
#include "archive/listing_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace dynalist::archive {
namespace {

std::string file(const std::string& relative) {
  std::ifstream in(std::string(DYNALIST_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ListingReader, TheProgramsOwnListingBlockByBlock) {
  const Listing l = read_listing(file("golden/regression/tvs14.lst"));
  ASSERT_EQ(l.components.size(), 2u);
  const ComponentBlock& truck = l.components[0];
  ASSERT_TRUE(truck.name && truck.nj && truck.ncon && truck.nrigs && truck.nfree);
  EXPECT_EQ(truck.name->read_as, "1.00");
  EXPECT_EQ(truck.nj->read_as, "8");
  EXPECT_EQ(truck.ncon->read_as, "2");
  EXPECT_EQ(truck.nfree->read_as, "6");
  for (const Matrix* m : {&truck.amass, &truck.damp, &truck.stiff, &truck.phi}) {
    ASSERT_TRUE(m->present);
    ASSERT_EQ(m->rows.size(), 8u);
    for (std::size_t r = 0; r < 8; ++r) {
      EXPECT_EQ(m->rows[r].number, static_cast<int>(r) + 1);
      EXPECT_EQ(m->rows[r].values.size(), 8u);
    }
  }
  // Table 3's -1.55000E+03 printed against its left neighbour: 0.-1.55000E+03.
  EXPECT_EQ(truck.damp.rows[2].values[6].read_as, "-1.55000E+03");
  EXPECT_EQ(truck.damp.rows[2].values[5].read_as, "0.");
  ASSERT_TRUE(truck.free_coordinates);
  EXPECT_EQ(truck.free_coordinates->size(), 6u);
  const ComponentBlock& body = l.components[1];
  EXPECT_EQ(body.name->read_as, "2.00");
  ASSERT_TRUE(body.free_coordinates);
  EXPECT_TRUE(body.free_coordinates->empty());  // NFREE = 0: no line at all
  EXPECT_EQ(body.amass.rows.size(), 2u);

  ASSERT_EQ(l.syntheses.size(), 1u);
  const SynthesisBlock& s = l.syntheses[0];
  EXPECT_EQ(s.ncomp->read_as, "3");
  EXPECT_EQ(s.nrowg->read_as, "4");
  EXPECT_EQ(s.prenam->size(), 3u);
  ASSERT_EQ(s.g.rows.size(), 18u);
  for (const Row& column : s.g.rows) EXPECT_EQ(column.values.size(), 4u);
  EXPECT_EQ(s.iarang->size(), 18u);

  ASSERT_EQ(l.results.size(), 1u);
  const ResultsBlock& r = l.results[0];
  EXPECT_EQ(r.eigenvalues.size(), 16u);
  ASSERT_EQ(r.vectors.size(), 16u);
  for (const Eigenvector& v : r.vectors) {
    ASSERT_TRUE(v.root);
    EXPECT_EQ(v.entries.size(), 18u);
  }
  EXPECT_EQ(r.vectors[0].root->real.read_as, "-5.2579332E+01");
  EXPECT_EQ(r.vectors[0].entries[10].imag.read_as, "0.");
  EXPECT_TRUE(l.unpaired.empty());
}

TEST(ListingReader, TheReportsScannedTable9) {
  const Listing l = read_listing(file("tests/data/archive/table9-scan.txt"));
  EXPECT_TRUE(l.components.empty());
  EXPECT_TRUE(l.syntheses.empty());
  ASSERT_EQ(l.results.size(), 1u);
  const ResultsBlock& r = l.results[0];
  ASSERT_EQ(r.eigenvalues.size(), 16u);
  EXPECT_EQ(r.eigenvalues[5].real.text, "-2.549456E+01");
  EXPECT_EQ(r.eigenvalues[5].real.line, 8);
  ASSERT_EQ(r.vectors.size(), 1u);
  const Eigenvector& v = r.vectors[0];
  EXPECT_EQ(v.root->imag.text, "-6.8707127E+01");
  ASSERT_EQ(v.entries.size(), 18u);
  EXPECT_EQ(v.entries[0].imag.text, "-2,9197367E-01");
  EXPECT_EQ(v.entries[0].imag.read_as, "-2.9197367E-01");
  EXPECT_EQ(v.entries[10].real.text, "1.000000CE+00");
  EXPECT_EQ(v.entries[10].real.read_as, "1.0000000E+00");
}

// The report's Table 6 as the scan ran it into one line, 'E' of 1.85000E+06 read as '2'.
TEST(ListingReader, HeadingsRunTogetherOnOneLine) {
  const Listing l = read_listing(
      "THE FOLLOWING INFORMATION IS FOR COMPONENT 2.00 THE TOTAL NUMBER OF COORDINATES (NJ) = 2 "
      "THE NUMBER OF CONSTRAINED COORDINATES (NCON ) = 0 THE NUMBER OF RIGID BODY COORDINATES "
      "(NRIGS) = 2 THE NUMBER OF FREE COORDINATES (NFREE)= 0 THE MASS MATRIX (AMASS) LISTED BY "
      "ROWS. ROW 1 1.70000E+03 0. ROW 2 1.850002+06 0. THE DAMPING MATRIX (DAMP) LISTED BY "
      "ROWS. ROW 1\n\n0. 0.\n\n2 0. 0.\n");
  ASSERT_EQ(l.components.size(), 1u);
  const ComponentBlock& c = l.components[0];
  EXPECT_EQ(c.name->read_as, "2.00");
  EXPECT_EQ(c.nj->read_as, "2");
  EXPECT_EQ(c.ncon->read_as, "0");
  EXPECT_EQ(c.nrigs->read_as, "2");
  EXPECT_EQ(c.nfree->read_as, "0");
  ASSERT_EQ(c.amass.rows.size(), 2u);
  EXPECT_EQ(c.amass.rows[0].values.size(), 2u);
  EXPECT_EQ(c.amass.rows[1].values.size(), 1u);  // 1.850002+06 is no number
  // DAMP: "ROW 1", its two zeros, then row 2 with its ROW lost ("2 0. 0."): NJ=2 a row.
  ASSERT_EQ(c.damp.rows.size(), 2u);
  EXPECT_EQ(c.damp.rows[1].number, 2);
  EXPECT_EQ(c.damp.rows[1].values.size(), 2u);
}

TEST(ListingReader, CarriageControlPresentOrLost) {
  const std::string with =
      "1EIGENVALUES\n  -5.257933E+01 -6.870713E+01\n"
      "0TRANSFORMED EIGENVECTOR FOR ROOT -5.2579332E+01 -6.8707127E+01\n"
      "0           REAL      IMAGINARY\n   7.3566261E-01 -2.9197367E-01\n";
  const std::string without =
      "EIGENVALUES\n-5.257933E+01 -6.870713E+01\n"
      "TRANSFORMED EIGENVECTOR FOR ROOT -5.2579332E+01 -6.8707127E+01\n"
      "REAL IMAGINARY\n7.3566261E-01 -2.9197367E-01\n";
  for (const std::string& text : {with, without}) {
    const Listing l = read_listing(text);
    ASSERT_EQ(l.results.size(), 1u);
    EXPECT_EQ(l.results[0].eigenvalues.size(), 1u);
    ASSERT_EQ(l.results[0].vectors.size(), 1u);
    ASSERT_EQ(l.results[0].vectors[0].entries.size(), 1u);
    EXPECT_EQ(l.results[0].vectors[0].entries[0].real.read_as, "7.3566261E-01");
  }
}

TEST(ListingReader, PageFurnitureAndMarkupAreSkipped) {
  const Listing l = read_listing(
      "#### EIGENVALUES\n"
      "-5.257933E+01\t-6.870713E+01\n"
      "- 12 -\n"
      "Table 9 (Continued)\n"
      "\n"
      "<b>-5.257933E+01</b>  6.870713E+01\n"
      "\\-5.257744E+01 -6.867808E+01\n");
  ASSERT_EQ(l.results.size(), 1u);
  ASSERT_EQ(l.results[0].eigenvalues.size(), 3u);
  EXPECT_EQ(l.results[0].eigenvalues[1].imag.read_as, "6.870713E+01");
  EXPECT_EQ(l.results[0].eigenvalues[2].real.read_as, "-5.257744E+01");
}

TEST(ListingReader, APairBrokenOverTwoLinesAndANumberAlone) {
  const Listing l = read_listing(
      "EIGENVALUES\n-5.257933E+01\n-6.870713E+01\n-5.257933E+01 6.870713E+01\n"
      "-5.257744E+01\n-5.257744E+01 6.867808E+01\n");
  ASSERT_EQ(l.results.size(), 1u);
  ASSERT_EQ(l.results[0].eigenvalues.size(), 3u);
  EXPECT_EQ(l.results[0].eigenvalues[0].imag.read_as, "-6.870713E+01");
  ASSERT_EQ(l.unpaired.size(), 1u);  // the real part alone on line 5
  EXPECT_EQ(l.unpaired[0].number.line, 5);
}

TEST(ListingReader, ProseEndsABlock) {
  const Listing l = read_listing(
      "EIGENVALUES\n-5.257933E+01 -6.870713E+01\n"
      "A convenient form for presentation of hunting analysis results is shown in Figure 8,\n"
      "with 2.5E+01 and 3.0E+00 in it.\n");
  ASSERT_EQ(l.results.size(), 1u);
  EXPECT_EQ(l.results[0].eigenvalues.size(), 1u);
}

TEST(ListingReader, ARunningHeaderOfWordsDoesNotEndTheBlock) {
  const Listing l = read_listing(
      "EIGENVALUES\n-5.257933E+01 -6.870713E+01\n\nDYNALIST INTERIM REPORT\n\n"
      "-5.257933E+01 6.870713E+01\n");
  ASSERT_EQ(l.results.size(), 1u);
  EXPECT_EQ(l.results[0].eigenvalues.size(), 2u);
}

TEST(ListingReader, LowerCaseTranscription) {
  const Listing l = read_listing(
      "eigenvalues\n-5.257933e+01 -6.870713e+01\ntransformed eigenvector for root "
      "-5.2579332e+01 -6.8707127e+01\nreal imaginary\n7.3566261e-01 -2.9197367e-01\n");
  ASSERT_EQ(l.results.size(), 1u);
  ASSERT_EQ(l.results[0].eigenvalues.size(), 1u);
  EXPECT_DOUBLE_EQ(l.results[0].eigenvalues[0].real.value, -52.57933);
  ASSERT_EQ(l.results[0].vectors.size(), 1u);
  EXPECT_EQ(l.results[0].vectors[0].entries.size(), 1u);
}

TEST(ListingReader, AMarkdownTranscriptionWithACaption) {
  const Listing l = read_listing(
      "## Table 9. Eigenvalues\n\n| Real | Imaginary |\n|---|---|\n"
      "| -5.257933E+01 | -6.870713E+01 |\n| -5.257933E+01 | 6.870713E+01 |\n\nPage 42\n\n"
      "TRANSFORMED EIGENVECTOR FOR ROOT\n-5.2579332E+01\n-6.8707127E+01\nREAL IMAGINARY\n"
      "7.3566261E-01 -2.9197367E-01\n");
  ASSERT_EQ(l.results.size(), 1u);
  EXPECT_EQ(l.results[0].eigenvalues.size(), 2u);
  ASSERT_EQ(l.results[0].vectors.size(), 1u);
  EXPECT_TRUE(l.results[0].vectors[0].root);
  EXPECT_EQ(l.results[0].vectors[0].entries.size(), 1u);
}

TEST(ListingReader, NothingRecognisable) {
  EXPECT_TRUE(read_listing("").empty());
  EXPECT_TRUE(read_listing(" $START NTYPE=4,$END\n1.0 2.0 3.0\n").empty());
  EXPECT_TRUE(read_listing("EIGENVALUES\nnone were printed\n").empty());
}

}  // namespace
}  // namespace dynalist::archive

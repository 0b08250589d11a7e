// Segment 1: residuals, eigenvector structure and normalisation, order, infinite roots.
#include <gtest/gtest.h>

#include "numeric/segments.hpp"
#include "numeric/state_form.hpp"
#include "tvs14.hpp"

namespace dynalist::numeric {
namespace {

struct FreePencil {
  MatrixXd a, b;
};

FreePencil free_pencil(const deck::Component& c) {
  const MatrixXd phi = view(c.phi).rightCols(c.nfree);
  FreePencil p;
  build_state_form<double>(phi.transpose() * view(c.amass) * phi,
                           phi.transpose() * view(c.damp) * phi,
                           phi.transpose() * view(c.stiff) * phi, p.a, p.b);
  return p;
}

TEST(Segment1, TruckModesSolveTheirPencil) {
  const deck::Component truck = testing::truck();
  const ComponentData d = compute_component_modes(truck).value();
  const FreePencil p = free_pencil(truck);
  ASSERT_EQ(d.mode_count(), 12);
  ASSERT_EQ(d.eigenvectors.rows, 12);
  const auto v = view(d.eigenvectors);
  for (int j = 0; j < d.mode_count(); ++j) {
    const cdouble l = d.eigenvalues[static_cast<std::size_t>(j)];
    const VectorXcd r = (l * p.a + p.b).cast<cdouble>() * v.col(j);
    EXPECT_LT(r.norm() / ((std::abs(l) * p.a.norm() + p.b.norm()) * v.col(j).norm()), 1e-14);
    // z = [y ; lambda y], lower half normalised to a largest component of exactly 1.
    EXPECT_LT((v.col(j).tail(6) - l * v.col(j).head(6)).norm(), 1e-12 * v.col(j).norm());
    EXPECT_EQ(v.col(j).tail(6).cwiseAbs().maxCoeff(), 1.0);
  }
  EXPECT_EQ(d.name, 1.0);
  EXPECT_EQ(d.phi, truck.phi);
  EXPECT_EQ(d.dropped_infinite, 0);
}

TEST(Segment1, OrderAscendingModulusPairsExactConjugatesNegativeFirst) {
  const ComponentData d = compute_component_modes(testing::truck()).value();
  for (std::size_t j = 0; j + 1 < d.eigenvalues.size(); ++j) {
    EXPECT_LE(std::abs(d.eigenvalues[j]), std::abs(d.eigenvalues[j + 1]) * (1 + 1e-10));
  }
  for (int j = 0; j + 1 < d.mode_count(); j += 2) {  // every truck mode is complex
    const auto uj = static_cast<std::size_t>(j);
    EXPECT_LT(d.eigenvalues[uj].imag(), 0.0);
    EXPECT_EQ(d.eigenvalues[uj + 1], std::conj(d.eigenvalues[uj]));
    EXPECT_EQ(view(d.eigenvectors).col(j + 1), view(d.eigenvectors).col(j).conjugate());
  }
}

deck::Component three_masses(double damper_on_massless) {
  deck::Component c;
  c.comnam = 4.0;
  c.nj = 3;
  c.nfree = 3;
  c.amass = deck::Matrix(3, 3);
  c.amass(0, 0) = 2.0;
  c.amass(1, 1) = 1.0;  // coordinate 3 massless
  c.damp = deck::Matrix(3, 3);
  c.damp(0, 0) = 0.1;
  c.damp(2, 2) = damper_on_massless;
  c.stiff = deck::Matrix(3, 3);
  const double k[3][3] = {{3, -1, -1}, {-1, 2, -0.5}, {-1, -0.5, 4}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.stiff(i, j) = k[i][j];
  c.phi = deck::Matrix(3, 3);
  for (int i = 0; i < 3; ++i) c.phi(i, i) = 1.0;
  return c;
}

TEST(Segment1, SingularFreeMassDropsAndCountsInfiniteRoots) {
  const ComponentData undamped = compute_component_modes(three_masses(0.0)).value();
  EXPECT_EQ(undamped.dropped_infinite, 2);
  EXPECT_EQ(undamped.mode_count(), 4);
  const ComponentData damped = compute_component_modes(three_masses(0.7)).value();
  EXPECT_EQ(damped.dropped_infinite, 1);  // the massless damper gives one first-order root
  EXPECT_EQ(damped.mode_count(), 5);
  EXPECT_EQ(damped.eigenvectors.cols, 5);
  for (cdouble l : damped.eigenvalues) EXPECT_TRUE(std::isfinite(std::abs(l)));
}

TEST(Segment1, NoFreeCoordinatesNoModes) {
  const ComponentData d = compute_component_modes(testing::body()).value();
  EXPECT_EQ(d.mode_count(), 0);
  EXPECT_EQ(d.eigenvectors.cols, 0);
  EXPECT_EQ(d.nrigs, 2);
}

TEST(Segment1, WrongPhiShapeIsAnInputErrorAtPhi) {
  deck::Origins origins;
  origins.set("PHI", 1, 1, diag::SourceRef{"deck", 41, 7, ""});
  diag::Sink sink;
  deck::Component c = testing::truck();
  c.phi = deck::Matrix(8, 7);
  EXPECT_THROW(deck::report_faults(compute_component_modes(c).faults(), origins, sink),
               diag::InputError);
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_EQ(sink.all()[0].where.card, 41);
  EXPECT_EQ(sink.all()[0].where.column, 7);
  EXPECT_NE(sink.all()[0].message.find("PHI"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::numeric

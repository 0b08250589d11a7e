// Massless coordinates (METHOD.md, "Singular mass (beyond 1974)"): random components and
// systems with massless free, rigid-body and constraint coordinates, damped and undamped,
// solved by segments 1-3 with every mode kept, against the directly coupled system solved in
// a form of its own (tests/support/direct.hpp: static condensation, then the linearization
// lambda [[M, 0], [0, I]] + [[C, K], [-I, 0]]); and the building blocks of massless.hpp.
#include "numeric/massless.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <string>

#include "direct.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"
#include "random_system.hpp"
#include "root_match.hpp"
#include "synthesis_helpers.hpp"

namespace dynalist::numeric {
namespace {

using reference::keep_modes;
using reference::lambdas;

// Spatial coordinate i of a component loses its mass, and its damping too (row and column) or
// keeps a damper of its own that clearly damps it (the random damping's diagonal may be near 0).
void make_massless(deck::Component& c, int i, bool undamped) {
  for (int j = 0; j < c.nj; ++j) {
    c.amass(i, j) = c.amass(j, i) = 0.0;
    if (undamped) c.damp(i, j) = c.damp(j, i) = 0.0;
  }
  if (!undamped) c.damp(i, i) = std::abs(c.damp(i, i)) + 1.0;
}

// A spatial coordinate of a random component that PHI maps from free coordinates too (its
// loss of mass makes the free mass singular), and one it maps from non-free ones only.
int free_coordinate(const testing::RandomComponent& r, int k) {
  std::vector<bool> interface(static_cast<std::size_t>(r.component.nj), false);
  for (int i : r.interface) interface[static_cast<std::size_t>(i)] = true;
  for (int i = 0; i < r.component.nj; ++i)
    if (!interface[static_cast<std::size_t>(i)] && k-- == 0) return i;
  return -1;
}

struct Case {
  const char* name;
  int body_free_massless = 0, truck_free_massless = 0;  // damped
  int truck_free_undamped = 0;                          // massless and undamped
  int truck_interface_massless = 0, body_interface_massless = 0;
};

// Segments 1-3 with every mode kept against the direct system; the counts must agree too.
void expect_exact_synthesis(const Case& k, unsigned seed) {
  std::mt19937 rng(seed);
  auto body = testing::random_component(rng, 7.0, 0, 3, 2);
  auto truck = testing::random_component(rng, 3.25, 2, 0, 4);
  for (int j = 0; j < k.body_free_massless; ++j)
    make_massless(body.component, free_coordinate(body, j), false);
  for (int j = 0; j < k.truck_free_massless; ++j)
    make_massless(truck.component, free_coordinate(truck, j), false);
  for (int j = 0; j < k.truck_free_undamped; ++j)
    make_massless(truck.component, free_coordinate(truck, k.truck_free_massless + j), true);
  for (int j = 0; j < k.truck_interface_massless; ++j)
    make_massless(truck.component, truck.interface[static_cast<std::size_t>(j)], false);
  for (int j = 0; j < k.body_interface_massless; ++j)
    make_massless(body.component, body.interface[static_cast<std::size_t>(j)], false);
  const deck::Segment3 syn = testing::random_constraints(rng, body, truck);

  const std::vector<ComponentData> file = {compute_component_modes(body.component).value(),
                                           compute_component_modes(truck.component).value()};
  int infinite = 0;
  const auto direct = reference::direct_coupled_roots(file, syn, &infinite);
  const auto edited = edit_modes(file, keep_modes(file)).value();
  for (auto form : {SynthesisOptions::Form::automatic, SynthesisOptions::Form::complex_only}) {
    SynthesisOptions options;
    options.form = form;
    const SynthesisResult r = synthesize(edited, syn, options).value();
    ASSERT_EQ(r.roots.size(), direct.size());
    EXPECT_EQ(r.system_size - static_cast<int>(r.roots.size()), r.dropped_infinite);
    EXPECT_LT(reference::worst_match(lambdas(r), direct, 1e-3), 1e-7);
    EXPECT_LT(reference::worst_match(direct, lambdas(r), 1e-3), 1e-7);
    for (const auto& root : r.roots) EXPECT_LT(root.residual, 1e-10) << root.lambda;
  }
}

const Case kCases[] = {
    {"massless damped free coordinate of the truck", 0, 1},
    {"two massless damped free coordinates of the truck", 0, 2},
    {"a massless damped free coordinate of body and truck", 1, 1},
    {"a massless undamped free coordinate of the truck (static vectors)", 0, 0, 1},
    {"a massless constraint coordinate of the truck", 0, 0, 0, 1},
    {"massless rigid-body coordinates of the body", 0, 0, 0, 0, 1},
    {"massless free, undamped free and constraint coordinates together", 0, 1, 1, 1, 1},
};

TEST(Massless, EveryFiniteModeKeptEqualsTheDirectlyCoupledSystem) {
  for (const Case& k : kCases) {
    for (unsigned seed = 1; seed <= 12; ++seed) {
      SCOPED_TRACE(std::string(k.name) + ", seed " + std::to_string(seed));
      expect_exact_synthesis(k, seed);
    }
  }
}

TEST(Massless, SegmentOneFindsEveryFiniteRootOfTheFreeCoordinates) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    auto truck = testing::random_component(rng, 3.25, 2, 0, 5);
    make_massless(truck.component, free_coordinate(truck, 0), false);
    if (seed % 2) make_massless(truck.component, free_coordinate(truck, 1), seed % 4 == 1);
    const ComponentData d = compute_component_modes(truck.component).value();
    // The free coordinates alone, fixed interface: PHI_f^T (M, C, K) PHI_f.
    const MatrixXd phi_f = view(truck.component.phi).rightCols(5);
    auto free = [&](const deck::Matrix& x) {
      return to_dense(MatrixXd(phi_f.transpose() * view(x) * phi_f));
    };
    int infinite = 0;
    const auto direct =
        reference::system_roots(free(truck.component.amass), free(truck.component.damp),
                                free(truck.component.stiff), &infinite);
    EXPECT_EQ(d.mode_count(), static_cast<int>(direct.size()));

    EXPECT_EQ(d.dropped_infinite, infinite);
    EXPECT_TRUE(d.massless.singular());
    EXPECT_LT(reference::worst_match(d.eigenvalues, direct, 1e-3), 1e-8);
    // Every mode is an eigenvector of the 1974 pencil: (lambda^2 M + lambda C + K) y = 0.
    for (int j = 0; j < d.mode_count(); ++j) {
      const cdouble l = d.eigenvalues[static_cast<std::size_t>(j)];
      const VectorXcd y = view(d.eigenvectors).col(j).head(5);
      const MatrixXcd q = l * l * view(free(truck.component.amass)).cast<cdouble>() +
                          l * view(free(truck.component.damp)).cast<cdouble>() +
                          view(free(truck.component.stiff)).cast<cdouble>();
      EXPECT_LT((q * y).norm(), 1e-10 * q.norm() * y.norm()) << l;
    }
  }
}

// The first case: a mass of 10 on a spring (1000) and damper (5) to a massless node
// on its own spring (300) and damper (20) to ground; the node is the rigid-body coordinate of
// a second component. The 1974 form printed -51.895 and +0.0579.
std::vector<ComponentData> node_on_ground(double node_mass) {
  deck::Component mass;
  mass.comnam = 1.0;
  mass.nj = 2, mass.ncon = 1, mass.nfree = 1;
  mass.amass = deck::Matrix(2, 2);
  mass.amass(0, 0) = 10.0;
  mass.damp = deck::Matrix(2, 2);
  mass.stiff = deck::Matrix(2, 2);
  const double c[2][2] = {{5, -5}, {-5, 5}}, k[2][2] = {{1000, -1000}, {-1000, 1000}};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) mass.damp(i, j) = c[i][j], mass.stiff(i, j) = k[i][j];
  mass.phi = deck::Matrix(2, 2);
  mass.phi(1, 0) = 1.0;  // ordered: the node (constraint), then the mass (free)
  mass.phi(0, 1) = 1.0;
  mass.ncorcn = {1};
  deck::Component node;
  node.comnam = 2.0;
  node.nj = 1, node.nrigs = 1;
  node.amass = deck::Matrix(1, 1);
  node.amass(0, 0) = node_mass;
  node.damp = deck::Matrix(1, 1);
  node.damp(0, 0) = 20.0;
  node.stiff = deck::Matrix(1, 1);
  node.stiff(0, 0) = 300.0;
  node.phi = deck::Matrix(1, 1);
  node.phi(0, 0) = 1.0;
  return {compute_component_modes(mass).value(), compute_component_modes(node).value()};
}

deck::Segment3 node_synthesis() {
  deck::Segment3 s;
  s.ncomp = 2, s.nrowg = 1;
  s.prenam = {1.0, 2.0};
  s.g = deck::Matrix(1, 3);
  s.g(0, 1) = 1.0;
  s.g(0, 2) = -1.0;
  s.iarang = {1, 3, 2};
  return s;
}

TEST(Massless, MassOnAMasslessNodeHasTheTrueRootsAndNoFakeInstability) {
  const auto file = node_on_ground(0.0);
  const SynthesisResult r =
      synthesize(edit_modes(file, keep_modes(file)).value(), node_synthesis()).value();
  ASSERT_EQ(r.roots.size(), 3u);
  EXPECT_NEAR(r.roots[0].lambda.real(), -51.17774394, 1e-7);
  EXPECT_NEAR(r.roots[1].lambda.real(), -0.61112803, 1e-7);
  EXPECT_NEAR(std::abs(r.roots[1].lambda.imag()), 4.80356274, 1e-7);
  for (const auto& root : r.roots) EXPECT_LT(root.lambda.real(), 0.0);
  EXPECT_EQ(r.dropped_infinite, 1);
  ASSERT_TRUE(r.massless.singular());
  ASSERT_EQ(r.massless.directions.cols, 1);
  EXPECT_EQ(r.massless.directions(1, 0), 1.0);  // the mass component's node coordinate
  EXPECT_EQ(r.massless.directions(2, 0), 1.0);  // the node component's own coordinate
  EXPECT_EQ(r.massless.directions(0, 0), 0.0);
}

TEST(Massless, ASmallNodeMassApproachesTheMasslessRoots) {
  auto roots = [&](double m) {
    const auto file = node_on_ground(m);
    const auto r = synthesize(edit_modes(file, keep_modes(file)).value(), node_synthesis()).value();
    std::vector<cdouble> out = lambdas(r);
    std::sort(out.begin(), out.end(),
              [](cdouble a, cdouble b) { return std::abs(a) < std::abs(b); });
    return out;
  };
  const auto massless = roots(0.0);
  double previous = 1e300;
  for (double m : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    const auto r = roots(m);
    ASSERT_EQ(r.size(), 4u) << m;  // the node's own fast root, near -25 / m, comes back
    EXPECT_LT(r[3].real(), -0.5 * 25.0 / m);
    const double gap = reference::worst_match(massless, {r[0], r[1], r[2]}, 1e-3);
    EXPECT_LT(gap, 0.5 * previous) << m;  // at least linear convergence in m
    previous = gap;
  }
  EXPECT_LT(previous, 1e-5);
}

TEST(Massless, FewerModesApproachTheFullSystemAsModesAreAdded) {
  std::mt19937 rng(11);
  auto body = testing::random_component(rng, 7.0, 0, 3, 2);
  auto truck = testing::random_component(rng, 3.25, 2, 0, 6);
  make_massless(truck.component, free_coordinate(truck, 0), false);
  make_massless(truck.component, truck.interface[0], false);
  const deck::Segment3 syn = testing::random_constraints(rng, body, truck);
  const std::vector<ComponentData> file = {compute_component_modes(body.component).value(),
                                           compute_component_modes(truck.component).value()};
  const auto direct = reference::direct_coupled_roots(file, syn);
  // The lowest direct roots (by modulus) against the synthesis with the truck's highest modes
  // dropped: the error shrinks as modes are added, and vanishes with all of them.
  std::vector<cdouble> low = direct;
  std::sort(low.begin(), low.end(), [](cdouble a, cdouble b) { return std::abs(a) < std::abs(b); });
  low.resize(4);
  double previous = 1e300;
  for (int drop : {6, 4, 2, 0}) {
    SynthesisOptions options;
    options.form = SynthesisOptions::Form::complex_only;
    const auto r =
        synthesize(edit_modes(file, keep_modes(file, drop)).value(), syn, options).value();
    const double gap = reference::worst_match(low, lambdas(r), 1e-3);
    EXPECT_LE(gap, previous * 1.01) << drop;
    previous = gap;
  }
  EXPECT_LT(previous, 1e-7);
}

TEST(Massless, ACombinationWithNothingOnItIsAnInputErrorNamingTheCoordinates) {
  std::mt19937 rng(3);
  auto truck = testing::random_component(rng, 3.25, 2, 0, 4);
  const int i = free_coordinate(truck, 1);
  make_massless(truck.component, i, true);
  for (int j = 0; j < truck.component.nj; ++j)
    truck.component.stiff(i, j) = truck.component.stiff(j, i) = 0.0;
  deck::Origins origins;
  diag::Sink sink;
  EXPECT_THROW(
      deck::report_faults(compute_component_modes(truck.component).faults(), origins, sink),
      diag::InputError);
  ASSERT_EQ(sink.error_count(), 1u);
  const std::string& message = sink.all().back().message;
  EXPECT_NE(message.find("can move with no mass, no damping and no stiffness"), std::string::npos)
      << message;
  EXPECT_NE(message.find("coordinate " + std::to_string(i + 1)), std::string::npos) << message;
}

TEST(Massless, MassRankAndTheReducedFormReproduceTheQuadraticProblem) {
  MatrixXd m(3, 3), c(3, 3), k(3, 3);
  m << 2, 1, 0, 1, 2, 0, 0, 0, 0;
  c << 1, 0, -1, 0, 1, 0, -1, 0, 3;
  k << 40, -10, 0, -10, 30, -5, 0, -5, 20;
  const MassRank mr = mass_rank(m);
  EXPECT_EQ(mr.order, 3);
  EXPECT_EQ(mr.rank, 2);
  EXPECT_LT((m * mr.null_space()).norm(), 1e-14);
  MatrixXd a, b;
  reduced_state_form(c, k, mr, a, b);
  ASSERT_EQ(a.rows(), 5);
  RealGeneralizedEigenSolver solver;
  ASSERT_EQ(solver.compute(b, -a, true), EigenStatus::ok);
  EXPECT_EQ(solver.infinite_count(), 0);  // the massless coordinate is damped
  const MatrixXcd v = solver.eigenvectors();
  for (int j = 0; j < 5; ++j) {
    const cdouble l = solver.eigenvalues()(j);
    const MatrixXcd q = l * l * m.cast<cdouble>() + l * c.cast<cdouble>() + k.cast<cdouble>();
    const VectorXcd y = v.col(j).head(3);
    EXPECT_LT((q * y).norm(), 1e-12 * q.norm() * y.norm()) << l;
  }
}

TEST(Massless, PencilStructureTellsRegularSingularAndHigherIndex) {
  MatrixXd a = MatrixXd::Zero(3, 3), b = MatrixXd::Identity(3, 3);
  a(0, 0) = 1.0;
  a(1, 1) = 2.0;  // one simple infinite root
  auto s = pencil_structure<double>(a, b);
  EXPECT_EQ(s.status, PencilStructure<double>::Status::regular);
  EXPECT_EQ(s.infinite.cols(), 1);
  b(2, 2) = 0.0;  // e_3 in the null space of both
  s = pencil_structure<double>(a, b);
  EXPECT_EQ(s.status, PencilStructure<double>::Status::singular);
  ASSERT_EQ(s.fault.cols(), 1);
  EXPECT_NEAR(std::abs(s.fault(2, 0)), 1.0, 1e-14);
  // A nilpotent pair at infinity (a Jordan block of size 2): regular but not simple.
  a = MatrixXd::Zero(2, 2);
  a(0, 1) = 1.0;
  b = MatrixXd::Identity(2, 2);
  EXPECT_EQ(pencil_structure<double>(a, b).status, PencilStructure<double>::Status::higher_index);
}

TEST(Massless, EchelonBasisShowsSingleCoordinatesAsUnitColumns) {
  MatrixXd d(4, 2);
  d << 0.6, 0.8, 0, 0, 0.8, -0.6, 0, 0;  // spans e_1 and e_3, rotated
  const MatrixXd e = echelon_basis(d);
  ASSERT_EQ(e.cols(), 2);
  EXPECT_EQ(e(0, 0), 1.0);
  EXPECT_EQ(e(2, 0), 0.0);
  EXPECT_EQ(e(2, 1), 1.0);
  EXPECT_EQ(e(0, 1), 0.0);
}

}  // namespace
}  // namespace dynalist::numeric

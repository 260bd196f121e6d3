// The supernodal copy of an LDL^T factor (fluid/detail/supernodal_solve.hpp) against the
// simplicial factor it is built from: the same solution to round-off, a residual at
// round-off, supernodes that are really found on a fill-reduced 2D operator, the exact
// (relaxation 0) blocks holding no zero that the simplicial factor does not, relaxed blocks
// that pad with zeros and still solve exactly, and the degenerate structures (diagonal,
// dense, 1 x 1). The quasi-definite Taylor–Hood operator itself is covered by
// test_fluid_interface (every solver with and without the supernodal solve).
// ctest-labels: unit;fluid
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include "check.hpp"
#include "ephyra/fluid/detail/supernodal_solve.hpp"
#include "ephyra/types.hpp"

using namespace ephyra;
using fluid::detail::SupernodalLdlt;

namespace {

using Simplicial = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;

// The 5-point Laplacian of an nx x ny grid, two unknowns per node coupled by a random
// symmetric 2 x 2 block (as the two velocity components of a node are), shifted to be
// positive definite, then symmetrically permuted by AMD.
SparseMatrix grid_operator(int nx, int ny, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const int n = 2 * nx * ny;
  std::vector<Eigen::Triplet<double>> t;
  auto node = [&](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = node(i, j);
      const double c = u(rng);
      t.emplace_back(2 * a, 2 * a, 8.0);
      t.emplace_back(2 * a + 1, 2 * a + 1, 8.0);
      t.emplace_back(2 * a, 2 * a + 1, c);
      t.emplace_back(2 * a + 1, 2 * a, c);
      const int nb[2] = {i + 1 < nx ? node(i + 1, j) : -1, j + 1 < ny ? node(i, j + 1) : -1};
      for (int b : nb) {
        if (b < 0) continue;
        for (int p = 0; p < 2; ++p)
          for (int q = 0; q < 2; ++q) {
            const double v = p == q ? -1.0 : u(rng);
            t.emplace_back(2 * a + p, 2 * b + q, v);
            t.emplace_back(2 * b + q, 2 * a + p, v);
          }
      }
    }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
  Eigen::AMDOrdering<int>()(a, pinv);
  SparseMatrix permuted(n, n);
  permuted = a.twistedBy(pinv.inverse());
  permuted.makeCompressed();
  return permuted;
}

struct Comparison {
  double difference = 0;  // |x_supernodal - x_simplicial| / |x_simplicial|
  double residual = 0;    // |b - A x_supernodal| / |b|
};

Comparison compare(const SparseMatrix& a, double relaxation, SupernodalLdlt& s, std::mt19937& rng) {
  Simplicial ldlt(a);
  EPHYRA_CHECK(ldlt.info() == Eigen::Success);
  s.build(ldlt.matrixL().nestedExpression(), ldlt.vectorD(), relaxation);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector b(a.rows());
  for (index_type i = 0; i < b.size(); ++i) b[i] = u(rng);
  const Vector reference = ldlt.solve(b);
  Vector x = b;
  s.solve_in_place(x);
  Comparison c;
  c.difference = (x - reference).norm() / reference.norm();
  c.residual = (b - a.template selfadjointView<Eigen::Lower>() * x).norm() / b.norm();
  return c;
}

// A fill-reduced 2D operator: many supernodes, the widest one spanning the top separator.
void grid_factor() {
  std::mt19937 rng(7);
  const SparseMatrix a = grid_operator(40, 30, rng);
  Simplicial ldlt(a);
  const index_type simplicial_entries = ldlt.matrixL().nestedExpression().nonZeros() + a.rows();
  SupernodalLdlt exact, relaxed;
  const Comparison e = compare(a, 0.0, exact, rng);
  const Comparison r = compare(a, 0.5, relaxed, rng);
  std::cout << "grid 40 x 30, 2 dofs per node (n = " << a.rows() << "): " << exact.supernodes()
            << " exact supernodes (widest " << exact.widest() << "), difference " << e.difference << ", residual "
            << e.residual << "; relaxation 0.5: " << relaxed.supernodes() << " supernodes, "
            << relaxed.stored_entries() - simplicial_entries << " explicit zeros, difference " << r.difference
            << ", residual " << r.residual << "\n";
  EPHYRA_CHECK(e.difference < 1e-13);
  EPHYRA_CHECK(e.residual < 1e-13);
  EPHYRA_CHECK(r.difference < 1e-13);
  EPHYRA_CHECK(r.residual < 1e-13);
  // The two components of a node are indistinguishable, so no supernode is narrower on
  // average than two columns, and the final separator (a grid line, 2 x 30 or more
  // unknowns) is dense in the factor.
  EPHYRA_CHECK(2 * static_cast<index_type>(exact.supernodes()) <= a.rows());
  EPHYRA_CHECK(exact.widest() >= 60);
  // Exact supernodes store precisely the simplicial nonzeros plus the unit diagonal.
  EPHYRA_CHECK(exact.stored_entries() == simplicial_entries);
  // Relaxation merges blocks by padding, never dropping, entries.
  EPHYRA_CHECK(relaxed.supernodes() < exact.supernodes());
  EPHYRA_CHECK(relaxed.stored_entries() > simplicial_entries);
}

// Degenerate structures: a diagonal matrix (every column its own supernode, no off-diagonal
// block), a dense one (a single supernode) and a 1 x 1; an indefinite diagonal included, as
// the quasi-definite fluid operator has negative pivots.
void degenerate_factors() {
  std::mt19937 rng(11);
  {
    SparseMatrix d(5, 5);
    for (int i = 0; i < 5; ++i) d.insert(i, i) = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + i);
    d.makeCompressed();
    SupernodalLdlt s;
    const Comparison c = compare(d, 0.0, s, rng);
    EPHYRA_CHECK(s.supernodes() == 5);
    EPHYRA_CHECK(s.widest() == 1 && s.tallest() == 0);
    EPHYRA_CHECK(c.residual < 1e-15);
  }
  {
    const int n = 12;
    Matrix m = Matrix::Random(n, n);
    m = (m * m.transpose()).eval() + n * Matrix::Identity(n, n);
    const SparseMatrix a = m.sparseView();
    SupernodalLdlt s;
    const Comparison c = compare(a, 0.0, s, rng);
    EPHYRA_CHECK(s.supernodes() == 1);
    EPHYRA_CHECK(s.widest() == n);
    EPHYRA_CHECK(c.difference < 1e-14);
    EPHYRA_CHECK(c.residual < 1e-14);
  }
  {
    SparseMatrix a(1, 1);
    a.insert(0, 0) = -4.0;
    a.makeCompressed();
    SupernodalLdlt s;
    const Comparison c = compare(a, 0.0, s, rng);
    EPHYRA_CHECK(s.supernodes() == 1);
    EPHYRA_CHECK(c.residual < 1e-15);
  }
}

void bad_input() {
  SupernodalLdlt s;
  SparseMatrix rectangular(3, 2);
  rectangular.makeCompressed();
  EPHYRA_CHECK(test::throws_with<std::invalid_argument>(
      [&] { s.build(rectangular, Vector::Ones(2)); }, "square"));
  SparseMatrix square(3, 3);
  square.makeCompressed();
  EPHYRA_CHECK(test::throws_with<std::invalid_argument>([&] { s.build(square, Vector::Ones(2)); }, "matching D"));
  Vector x = Vector::Ones(3);
  EPHYRA_CHECK(test::throws_with<std::invalid_argument>([&] { s.solve_in_place(x); }, "none was built"));
  s.build(square, Vector::Ones(3));  // L = 0, D = I
  s.solve_in_place(x);
  EPHYRA_CHECK_NEAR(x, Vector::Ones(3), 0.0);
  Vector wrong = Vector::Ones(4);
  EPHYRA_CHECK(test::throws_with<std::invalid_argument>([&] { s.solve_in_place(wrong); }, "does not match"));
  // an empty system builds and solves an empty vector
  SparseMatrix empty(0, 0);
  empty.makeCompressed();
  s.build(empty, Vector(0));
  Vector none(0);
  s.solve_in_place(none);
  EPHYRA_CHECK(s.supernodes() == 0 && s.size() == 0);
}

}  // namespace

int main() {
  grid_factor();
  degenerate_factors();
  bad_input();
  return ephyra::test::report();
}

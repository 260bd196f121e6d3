// Supernodal storage of a sparse LDL^T factor, for fast repeated back-solves.
//
// A simplicial factor (Eigen's SimplicialLDLT) keeps L column by column: every nonzero
// carries its own row index, and a triangular solve walks them one at a time with an
// indirect load and store each. Near the root of the elimination tree, consecutive columns
// share their row structure (a supernode: column j's only child is j - 1 and
// struct(L_{*,j-1}) = {j} U struct(L_{*,j})). Stored as one dense column-major block with a
// single list of row indices, a supernode's part of a solve is a dense unit-triangular
// solve on its diagonal block plus one dense matrix-vector product with its off-diagonal
// block, gathered from or scattered into the solution. That streams 8 bytes per nonzero
// instead of 12 and runs the inner loops on contiguous memory (Liu, Ng & Peyton, "On
// finding supernodes for sparse matrix computations", SIAM J. Matrix Anal. Appl. 14, 1993;
// Davis, "Direct Methods for Sparse Linear Systems", SIAM 2006, ch. 4 and 9).
//
// Relaxation (Ashcraft & Grimes 1989) merges a column into the supernode of its child even
// when their structures differ, storing the difference as explicit zeros, as long as the
// zeros stay below a fraction of the block: fewer, wider blocks for a little extra work.
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "ephyra/types.hpp"

namespace ephyra::fluid::detail {

class SupernodalLdlt {
 public:
  /// \brief Copies a factor A = L D L^T into supernodal blocks.
  ///
  /// `strict_lower` is L without its unit diagonal, column-compressed with the row indices
  /// of every column sorted (as SimplicialLDLT::matrixL().nestedExpression() holds it);
  /// `diagonal` is D. `relaxation` is the largest fraction of explicit zeros a merged block
  /// may hold (0: exact, fundamental supernodes only).
  void build(const SparseMatrix& strict_lower, const Vector& diagonal, double relaxation = 0.0) {
    const index_type n = strict_lower.cols();
    if (strict_lower.rows() != n || diagonal.size() != n || !strict_lower.isCompressed())
      throw std::invalid_argument("SupernodalLdlt::build: needs a square, compressed L and a matching D");
    m_n = n;
    m_first.assign(1, 0);
    m_row_start.assign(1, 0);
    m_value_start.assign(1, 0);
    m_rows.clear();
    m_values.clear();
    m_inverse_diagonal.resize(0);
    m_widest = m_tallest = 0;
    if (n == 0) return;
    const int* outer = strict_lower.outerIndexPtr();
    const int* inner = strict_lower.innerIndexPtr();
    const double* values = strict_lower.valuePtr();
    auto count = [&](index_type j) { return static_cast<index_type>(outer[j + 1] - outer[j]); };
    auto parent = [&](index_type j) { return count(j) > 0 ? static_cast<index_type>(inner[outer[j]]) : index_type{-1}; };

    // Partition the columns into chains c0 -> c0 + 1 -> ... of the elimination tree. The
    // block of a chain is [c0, last] U struct(L_{*,last}): every earlier column's structure
    // lies inside it, because struct(L_{*,j}) \ {parent(j)} is a subset of struct(L_{*,parent(j)}).
    index_type actual = count(0) + 1;  // nonzeros of the current block, diagonal included
    for (index_type j = 1; j < n; ++j) {
      const index_type c0 = m_first.back();
      bool merge = parent(j - 1) == j;
      if (merge) {
        const index_type w = j - c0 + 1;
        const index_type m = w + count(j);
        const index_type stored = w * m - w * (w - 1) / 2;
        const index_type nonzeros = actual + count(j) + 1;
        merge = static_cast<double>(stored - nonzeros) <= relaxation * static_cast<double>(stored);
      }
      if (merge) {
        actual += count(j) + 1;
      } else {
        m_first.push_back(j);
        actual = count(j) + 1;
      }
    }
    m_first.push_back(n);
    const std::size_t supernodes = m_first.size() - 1;

    // Rows and dense blocks.
    m_row_start.assign(supernodes + 1, 0);
    m_value_start.assign(supernodes + 1, 0);
    for (std::size_t s = 0; s < supernodes; ++s) {
      const index_type w = m_first[s + 1] - m_first[s];
      const index_type m = w + count(m_first[s + 1] - 1);
      m_row_start[s + 1] = m_row_start[s] + m;
      m_value_start[s + 1] = m_value_start[s] + m * w;
    }
    m_rows.resize(static_cast<std::size_t>(m_row_start.back()));
    m_values.assign(static_cast<std::size_t>(m_value_start.back()), 0.0);
    std::vector<index_type> local(static_cast<std::size_t>(n), -1);
    for (std::size_t s = 0; s < supernodes; ++s) {
      const index_type c0 = m_first[s], w = m_first[s + 1] - c0;
      const index_type last = m_first[s + 1] - 1;
      index_type* rows = m_rows.data() + m_row_start[s];
      for (index_type k = 0; k < w; ++k) rows[k] = c0 + k;
      for (index_type p = outer[last]; p < outer[last + 1]; ++p) rows[w + p - outer[last]] = inner[p];
      const index_type m = m_row_start[s + 1] - m_row_start[s];
      for (index_type k = 0; k < m; ++k) local[static_cast<std::size_t>(rows[k])] = k;
      double* block = m_values.data() + m_value_start[s];
      for (index_type k = 0; k < w; ++k) {
        const index_type c = c0 + k;
        block[k * m + k] = 1.0;
        for (index_type p = outer[c]; p < outer[c + 1]; ++p) {
          const index_type r = local[static_cast<std::size_t>(inner[p])];
          if (r < 0) throw std::logic_error("SupernodalLdlt::build: a column's structure is not in its block");
          block[k * m + r] = values[p];
        }
      }
      for (index_type k = 0; k < m; ++k) local[static_cast<std::size_t>(rows[k])] = -1;
      m_widest = std::max(m_widest, w);
      m_tallest = std::max(m_tallest, m - w);
    }
    m_inverse_diagonal = diagonal.cwiseInverse();
    m_work.resize(m_tallest);
  }

  /// \brief x <- A^{-1} x: forward substitution with L, scaling by D^{-1}, backward with L^T.
  /// Allocates nothing.
  void solve_in_place(Vector& x) const {
    if (x.size() != m_n || m_first.empty())
      throw std::invalid_argument("SupernodalLdlt::solve_in_place: the vector does not match the factor (or none was built)");
    using Block = Eigen::Map<const Matrix, 0, Eigen::OuterStride<>>;
    const std::size_t supernodes = m_first.size() - 1;
    double* xv = x.data();
    for (std::size_t s = 0; s < supernodes; ++s) {
      const auto [c0, w, h, block, below] = panel(s);
      // A block whose part of x is still zero contributes nothing: with a sparse right-hand side
      // (a point force, a unit influence column) the forward pass touches only the supernodes
      // on the elimination-tree paths from its nonzeros to the root.
      if (std::all_of(xv + c0, xv + c0 + w, [](double v) { return v == 0.0; })) continue;
      const index_type m = w + h;
      auto xs = x.segment(c0, w);
      if (w > 1) Block(block, w, w, Eigen::OuterStride<>(m)).triangularView<Eigen::UnitLower>().solveInPlace(xs);
      if (h == 0) continue;
      if (w == 1) {
        const double xj = xv[c0];
        for (index_type k = 0; k < h; ++k) xv[below[k]] -= block[1 + k] * xj;
      } else {
        auto t = m_work.head(h);
        t.noalias() = Block(block + w, h, w, Eigen::OuterStride<>(m)) * xs;
        for (index_type k = 0; k < h; ++k) xv[below[k]] -= t[k];
      }
    }
    x.array() *= m_inverse_diagonal.array();
    for (std::size_t s = supernodes; s-- > 0;) {
      const auto [c0, w, h, block, below] = panel(s);
      const index_type m = w + h;
      auto xs = x.segment(c0, w);
      if (h > 0) {
        if (w == 1) {
          double sum = 0;
          for (index_type k = 0; k < h; ++k) sum += block[1 + k] * xv[below[k]];
          xv[c0] -= sum;
        } else {
          auto t = m_work.head(h);
          for (index_type k = 0; k < h; ++k) t[k] = xv[below[k]];
          xs.noalias() -= Block(block + w, h, w, Eigen::OuterStride<>(m)).transpose() * t;
        }
      }
      if (w > 1)
        Block(block, w, w, Eigen::OuterStride<>(m)).transpose().triangularView<Eigen::UnitUpper>().solveInPlace(xs);
    }
  }

  [[nodiscard]] index_type size() const { return m_n; }
  [[nodiscard]] std::size_t supernodes() const { return m_first.empty() ? 0 : m_first.size() - 1; }
  /// \brief Widest supernode (columns) and tallest off-diagonal block (rows).
  [[nodiscard]] index_type widest() const { return m_widest; }
  [[nodiscard]] index_type tallest() const { return m_tallest; }
  /// \brief Entries a solve reads: the lower trapezoid of every block, unit diagonal included.
  [[nodiscard]] index_type stored_entries() const {
    index_type total = 0;
    for (std::size_t s = 0; s < supernodes(); ++s) {
      const Panel p = panel(s);
      total += p.width * (p.width + p.height) - p.width * (p.width - 1) / 2;
    }
    return total;
  }
  /// \brief Memory of the blocks, row lists and D (bytes).
  [[nodiscard]] std::size_t bytes() const {
    return m_values.size() * sizeof(double) + m_rows.size() * sizeof(index_type) +
           static_cast<std::size_t>(m_inverse_diagonal.size()) * sizeof(double);
  }

 private:
  // Supernode s: columns [first, first + width), an m x width block (m = width + height)
  // whose first `width` rows are those columns and whose rows below are `below`.
  struct Panel {
    index_type first, width, height;
    const double* block;
    const index_type* below;
  };
  [[nodiscard]] Panel panel(std::size_t s) const {
    const index_type c0 = m_first[s], w = m_first[s + 1] - c0;
    return {c0, w, m_row_start[s + 1] - m_row_start[s] - w, m_values.data() + m_value_start[s],
            m_rows.data() + m_row_start[s] + w};
  }

  index_type m_n = 0;
  std::vector<index_type> m_first;        // first column of each supernode, then n
  std::vector<index_type> m_row_start;    // offsets into m_rows
  std::vector<index_type> m_value_start;  // offsets into m_values
  std::vector<index_type> m_rows;         // the block's columns, then its rows below
  std::vector<double> m_values;           // column-major m x w blocks
  Vector m_inverse_diagonal;
  index_type m_widest = 0, m_tallest = 0;
  mutable Vector m_work;
};

}  // namespace ephyra::fluid::detail

// Geometric nested-dissection ordering of the Taylor–Hood tensor grid (George 1973):
// element-edge node lines cut the grid into independent halves, which are ordered
// first, the separator last, recursively. Used as a fill-reducing permutation for LDL^T.
#pragma once

#include <algorithm>
#include <vector>

#include "ephyra/types.hpp"

namespace ephyra::fluid::detail {

/// Dof layout the ordering needs: velocity node (i, j) of an nvx x nvy node grid holds
/// dofs 2 (j nvx + i) and +1; pressure node (i/2, j/2) exists at even (i, j) and holds
/// dof n_velocity + (j/2) npx + i/2.
struct NestedDissection {
  int nvx;
  int nvy;
  index_type n_velocity;
  int npx;
  std::vector<int> new_index;  // new_index[old dof] = position in the elimination order
  int next = 0;

  // Numbers a block of nodes: all velocity dofs first, then the block's pressure dofs
  // (a pressure eliminated before the velocities it couples to would pivot on -eps).
  void number_block(int i0, int i1, int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        const int node = j * nvx + i;
        new_index[static_cast<std::size_t>(2 * node)] = next++;
        new_index[static_cast<std::size_t>(2 * node + 1)] = next++;
      }
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i)
        if (i % 2 == 0 && j % 2 == 0) new_index[static_cast<std::size_t>(n_velocity + (j / 2) * npx + i / 2)] = next++;
  }

  // Orders the node block [i0, i1) x [j0, j1).
  void dissect(int i0, int i1, int j0, int j1) {
    const int wi = i1 - i0;
    const int wj = j1 - j0;
    if (wi <= 0 || wj <= 0) return;
    if (wi * wj <= 64 || (wi < 5 && wj < 5)) {
      number_block(i0, i1, j0, j1);
      return;
    }
    // Separator on an element-edge line (even node index) near the middle of the longer side.
    if (wi >= wj) {
      int k = i0 + wi / 2;
      if (k % 2 != 0) ++k;
      if (k >= i1 - 1) k -= 2;
      if (k <= i0) {
        number_block(i0, i1, j0, j1);
        return;
      }
      dissect(i0, k, j0, j1);
      dissect(k + 1, i1, j0, j1);
      number_block(k, k + 1, j0, j1);
    } else {
      int k = j0 + wj / 2;
      if (k % 2 != 0) ++k;
      if (k >= j1 - 1) k -= 2;
      if (k <= j0) {
        number_block(i0, i1, j0, j1);
        return;
      }
      dissect(i0, i1, j0, k);
      dissect(i0, i1, k + 1, j1);
      number_block(i0, i1, k, k + 1);
    }
  }
};

/// \brief The nested-dissection permutation (indices()[old] = new) of a Q2Q1 grid.
inline Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> nested_dissection_ordering(
    int elements_x, int elements_y) {
  NestedDissection nd;
  nd.nvx = 2 * elements_x + 1;
  nd.nvy = 2 * elements_y + 1;
  nd.npx = elements_x + 1;
  nd.n_velocity = 2 * static_cast<index_type>(nd.nvx) * nd.nvy;
  const index_type n = nd.n_velocity + static_cast<index_type>(elements_x + 1) * (elements_y + 1);
  nd.new_index.assign(static_cast<std::size_t>(n), -1);
  nd.dissect(0, nd.nvx, 0, nd.nvy);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm(static_cast<int>(n));
  for (index_type i = 0; i < n; ++i) perm.indices()[i] = nd.new_index[static_cast<std::size_t>(i)];
  return perm;
}

/// \brief Moves every pressure dof that an ordering would eliminate before all of its
/// (coupled) velocity dofs to just after the first of them. Its LDL^T pivot is then
/// -eps - (Schur-complement contributions) instead of the bare -eps, which would amplify
/// the velocity entries by |B|^2 / eps and cost digits (the quasi-definite factor exists
/// for every ordering, Vanderbei 1995, but is only accurate when no pivot is tiny).
/// P.indices()[old] = new, on input and output; A is the symmetric operator (full storage).
inline void defer_pressure_pivots(const SparseMatrix& a, index_type n_velocity,
                                  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>& perm) {
  const index_type n = a.rows();
  std::vector<double> key(static_cast<std::size_t>(n));
  for (index_type j = 0; j < n; ++j) {
    const int own = perm.indices()[j];
    key[static_cast<std::size_t>(j)] = own;
    if (j < n_velocity) continue;
    int first_velocity = -1;
    for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
      if (it.row() >= n_velocity || it.value() == 0.0) continue;
      const int pos = perm.indices()[it.row()];
      if (first_velocity < 0 || pos < first_velocity) first_velocity = pos;
    }
    if (first_velocity >= 0 && own < first_velocity) key[static_cast<std::size_t>(j)] = first_velocity + 0.5;
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  for (index_type j = 0; j < n; ++j) order[static_cast<std::size_t>(j)] = static_cast<int>(j);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return key[static_cast<std::size_t>(x)] < key[static_cast<std::size_t>(y)];
  });
  for (index_type k = 0; k < n; ++k) perm.indices()[order[static_cast<std::size_t>(k)]] = static_cast<int>(k);
}

}  // namespace ephyra::fluid::detail

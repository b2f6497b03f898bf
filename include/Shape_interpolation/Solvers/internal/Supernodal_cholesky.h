// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H
#define SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H

// A supernodal LL^T factorization whose numeric phase and solves are reentrant: CHOLMOD's
// symbolic analysis (the supernodes and their rows, copied out of CHOLMOD), then a
// left-looking numeric factorization and triangular solves on dense blocks with Eigen's
// kernels, in buffers the factor owns. No BLAS and no OpenMP are called, so factors in
// several threads run at once, and the result does not depend on the thread or the BLAS.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cholmod.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <numeric>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// The supernodal LL^T factorization of the symmetric positive definite matrices of one
/// pattern, given by their upper triangle, in the given order (CHOLMOD's analysis only
/// postorders the elimination tree and amalgamates supernodes as CHOLMOD does by default).
/// One user at a time; distinct factors are independent of each other. The interface of
/// `Sparse_cholesky` (which wraps it), without the virtual calls.
class Supernodal_factorization
{
public:
  /// The matrix type (the upper triangle is read).
  typedef Eigen::SparseMatrix<double> MatrixType;

  /// The symbolic analysis of the pattern of `upper`.
  void analyzePattern(const MatrixType& upper)
  {
    m_values.reset();
    MatrixType pattern = upper;
    pattern.makeCompressed();
    if(!copy_symbolic_analysis(pattern))
    {
      m_n = -1; // no factorize() matches
      m_info = Eigen::InvalidInput;
      return;
    }
    locate_entries(pattern);
    m_info = Eigen::Success;
  }

  /// The numeric factorization of `upper` (the analysed pattern).
  void factorize(const MatrixType& upper)
  {
    if(upper.nonZeros() != m_stored_entries || upper.rows() != m_n || !upper.isCompressed())
    {
      m_info = Eigen::InvalidInput;
      return;
    }
    if(!m_values)
      m_values.reset(new double[m_value_count]); // filled supernode by supernode
    m_info = factorize_supernodes(upper.valuePtr()) ? Eigen::Success : Eigen::NumericalIssue;
  }

  /// `Eigen::Success` after a factorization of a positive definite matrix.
  Eigen::ComputationInfo info() const { return m_info; }

  /// The solution of A x = b with the last factorization; not a number in every entry
  /// unless it succeeded.
  Eigen::VectorXd solve(const Eigen::VectorXd& b)
  {
    if(m_info != Eigen::Success || !m_values || b.size() != m_n)
      return Eigen::VectorXd::Constant(b.size(), std::numeric_limits<double>::quiet_NaN());
    Eigen::VectorXd y(m_n);
    for(int k = 0; k < m_n; ++k)
      y[k] = b[m_permutation[static_cast<std::size_t>(k)]];
    forward_substitution(y);
    backward_substitution(y);
    Eigen::VectorXd x(m_n);
    for(int k = 0; k < m_n; ++k)
      x[m_permutation[static_cast<std::size_t>(k)]] = y[k];
    return x;
  }

  /// After `analyzePattern()`: CHOLMOD's count of the factorization's operations.
  double factorization_flops() const { return m_flops; }

private:
  typedef Eigen::Map<Eigen::MatrixXd> Block;

  int columns(int j) const { return m_first_column[j + 1] - m_first_column[j]; }
  int rows(int j) const { return m_first_row[j + 1] - m_first_row[j]; }
  Block block(int j)
  {
    return Block(m_values.get() + m_first_value[j], rows(j), columns(j));
  }
  // The global (permuted) row index of the r-th row of supernode j.
  int row(int j, int r) const { return m_row_indices[static_cast<std::size_t>(m_first_row[j] + r)]; }

  // CHOLMOD's supernodal symbolic analysis of `pattern` (compressed), copied into the
  // factor's arrays; false if CHOLMOD refuses the matrix.
  // \throws std::bad_alloc if CHOLMOD runs out of memory.
  bool copy_symbolic_analysis(MatrixType& pattern)
  {
    // CHOLMOD's workspace and factor, released however the copy ends.
    struct Analysis
    {
      Analysis() { cholmod_start(&common); }
      ~Analysis()
      {
        cholmod_free_factor(&factor, &common);
        cholmod_finish(&common);
      }
      cholmod_common common;
      cholmod_factor* factor = nullptr;
    } analysis;
    cholmod_common& common = analysis.common;
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_NATURAL;
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.print = 0;
    cholmod_sparse a{}; // a view of `pattern` (CHOLMOD's interface is not const)
    a.nrow = a.ncol = static_cast<std::size_t>(pattern.rows());
    a.nzmax = static_cast<std::size_t>(pattern.nonZeros());
    a.p = pattern.outerIndexPtr();
    a.i = pattern.innerIndexPtr();
    a.x = pattern.valuePtr();
    a.stype = 1;
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    const cholmod_factor* factor = analysis.factor = cholmod_analyze(&a, &common);
    if(common.status == CHOLMOD_OUT_OF_MEMORY)
      throw std::bad_alloc();
    if(factor == nullptr || !factor->is_super)
      return false;
    const int* super = static_cast<const int*>(factor->super);
    const int* pi = static_cast<const int*>(factor->pi);
    const int* px = static_cast<const int*>(factor->px);
    const int* s = static_cast<const int*>(factor->s);
    const int* perm = static_cast<const int*>(factor->Perm);
    const std::size_t nsuper = factor->nsuper;
    m_n = static_cast<int>(factor->n);
    m_first_column.assign(super, super + nsuper + 1);
    m_first_row.assign(pi, pi + nsuper + 1);
    m_first_value.assign(px, px + nsuper + 1);
    m_row_indices.assign(s, s + pi[nsuper]);
    m_permutation.assign(perm, perm + m_n);
    m_supernode_of.resize(static_cast<std::size_t>(m_n));
    for(std::size_t j = 0; j < nsuper; ++j)
      std::fill(m_supernode_of.begin() + super[j], m_supernode_of.begin() + super[j + 1], static_cast<int>(j));
    m_value_count = static_cast<std::size_t>(px[nsuper]);
    m_flops = common.fl;
    return true;
  }

  // Where each stored entry of the upper triangle goes in the supernodes' blocks (entries
  // below the diagonal are not read), supernode by supernode.
  void locate_entries(const MatrixType& upper)
  {
    const int nsuper = static_cast<int>(m_first_column.size()) - 1;
    std::vector<int> inverse(static_cast<std::size_t>(m_n));
    for(int k = 0; k < m_n; ++k)
      inverse[static_cast<std::size_t>(m_permutation[static_cast<std::size_t>(k)])] = k;
    // The entries of each column of the permuted lower triangle (row, index in `upper`), by
    // a counting sort on the column.
    const int* outer = upper.outerIndexPtr();
    const int* inner = upper.innerIndexPtr();
    std::vector<std::size_t> start(static_cast<std::size_t>(m_n) + 1, 0);
    for(int pass = 0; pass < 2; ++pass)
    {
      if(pass == 1)
        m_entries.resize(start.back());
      for(int c = 0; c < m_n; ++c)
        for(int e = outer[c]; e < outer[c + 1]; ++e)
          if(inner[e] <= c)
          {
            const int pr = inverse[static_cast<std::size_t>(inner[e])], pc = inverse[static_cast<std::size_t>(c)];
            const std::size_t column = static_cast<std::size_t>((std::min)(pr, pc));
            if(pass == 0)
              ++start[column + 1];
            else
              m_entries[start[column]++] = {static_cast<std::size_t>(e), static_cast<std::size_t>((std::max)(pr, pc))};
          }
      if(pass == 0)
        std::partial_sum(start.begin(), start.end(), start.begin());
    }
    // start[c] is now the end of column c's entries: their rows become positions in the blocks.
    std::vector<int> local(static_cast<std::size_t>(m_n)); // a row's index in the current supernode
    m_first_entry.assign(static_cast<std::size_t>(nsuper) + 1, 0);
    std::size_t most_rows = 0, most_columns = 0;
    for(int j = 0; j < nsuper; ++j)
    {
      for(int r = 0; r < rows(j); ++r)
        local[static_cast<std::size_t>(row(j, r))] = r;
      for(int k = m_first_column[j]; k < m_first_column[j + 1]; ++k)
        for(std::size_t e = k == 0 ? 0 : start[static_cast<std::size_t>(k) - 1]; e < start[static_cast<std::size_t>(k)]; ++e)
          m_entries[e].position = static_cast<std::size_t>(k - m_first_column[j]) * static_cast<std::size_t>(rows(j)) +
                                  static_cast<std::size_t>(local[m_entries[e].position]);
      m_first_entry[static_cast<std::size_t>(j) + 1] = start[static_cast<std::size_t>(m_first_column[j + 1]) - 1];
      most_rows = (std::max)(most_rows, static_cast<std::size_t>(rows(j)));
      most_columns = (std::max)(most_columns, static_cast<std::size_t>(columns(j)));
    }
    m_stored_entries = upper.nonZeros();
    m_workspace.assign(most_rows * most_columns, 0.);
  }

  // Left-looking numeric factorization of the matrix of stored values `a`, supernode by
  // supernode; false if a pivot is not positive.
  bool factorize_supernodes(const double* a)
  {
    const int nsuper = static_cast<int>(m_first_column.size()) - 1;
    std::vector<int> local(static_cast<std::size_t>(m_n));
    // Linked lists of the supernodes that update supernode j next, and where they are.
    std::vector<int> head(static_cast<std::size_t>(nsuper), -1), next(static_cast<std::size_t>(nsuper), -1),
      position(static_cast<std::size_t>(nsuper), 0);
    for(int j = 0; j < nsuper; ++j)
    {
      const int k1 = m_first_column[j], k2 = m_first_column[j + 1];
      for(int r = 0; r < rows(j); ++r)
        local[static_cast<std::size_t>(row(j, r))] = r;
      Block lj = block(j);
      lj.setZero();
      for(std::size_t e = m_first_entry[static_cast<std::size_t>(j)]; e < m_first_entry[static_cast<std::size_t>(j) + 1]; ++e)
        lj.data()[m_entries[e].position] = a[m_entries[e].index];
      for(int d = head[static_cast<std::size_t>(j)]; d != -1;)
      {
        const int following = next[static_cast<std::size_t>(d)];
        const int p1 = position[static_cast<std::size_t>(d)];
        int p2 = p1;
        while(p2 < rows(d) && row(d, p2) < k2)
          ++p2;
        const Block ld = block(d);
        Block update(m_workspace.data(), rows(d) - p1, p2 - p1);
        update.noalias() = ld.middleRows(p1, rows(d) - p1) * ld.middleRows(p1, p2 - p1).transpose();
        for(int c = 0; c < p2 - p1; ++c)
        {
          const int target_column = row(d, p1 + c) - k1;
          for(int r = c; r < rows(d) - p1; ++r)
            lj(local[static_cast<std::size_t>(row(d, p1 + r))], target_column) -= update(r, c);
        }
        link(d, p2, head, next, position);
        d = following;
      }
      auto diagonal = lj.topRows(k2 - k1);
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<> > > llt(diagonal);
      if(llt.info() != Eigen::Success || !diagonal.diagonal().allFinite())
        return false;
      if(rows(j) > k2 - k1)
      {
        auto below = lj.bottomRows(rows(j) - (k2 - k1));
        diagonal.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(below);
      }
      link(j, k2 - k1, head, next, position);
    }
    return true;
  }

  // Puts supernode d, whose rows from its p-th on still update later supernodes, into the
  // list of the supernode that its p-th row belongs to.
  void link(int d, int p, std::vector<int>& head, std::vector<int>& next, std::vector<int>& position) const
  {
    if(p >= rows(d))
      return;
    const int target = m_supernode_of[static_cast<std::size_t>(row(d, p))];
    position[static_cast<std::size_t>(d)] = p;
    next[static_cast<std::size_t>(d)] = head[static_cast<std::size_t>(target)];
    head[static_cast<std::size_t>(target)] = d;
  }

  void forward_substitution(Eigen::VectorXd& y)
  {
    const int nsuper = static_cast<int>(m_first_column.size()) - 1;
    for(int j = 0; j < nsuper; ++j)
    {
      const int k1 = m_first_column[j], width = columns(j);
      const Block lj = block(j);
      auto yj = y.segment(k1, width);
      lj.topRows(width).triangularView<Eigen::Lower>().solveInPlace(yj);
      Eigen::Map<Eigen::VectorXd> below(m_workspace.data(), rows(j) - width);
      below.noalias() = lj.bottomRows(rows(j) - width) * yj;
      for(int r = width; r < rows(j); ++r)
        y[row(j, r)] -= below[r - width];
    }
  }

  void backward_substitution(Eigen::VectorXd& y)
  {
    const int nsuper = static_cast<int>(m_first_column.size()) - 1;
    for(int j = nsuper - 1; j >= 0; --j)
    {
      const int k1 = m_first_column[j], width = columns(j);
      const Block lj = block(j);
      Eigen::Map<Eigen::VectorXd> below(m_workspace.data(), rows(j) - width);
      for(int r = width; r < rows(j); ++r)
        below[r - width] = y[row(j, r)];
      auto yj = y.segment(k1, width);
      yj.noalias() -= lj.bottomRows(rows(j) - width).transpose() * below;
      lj.topRows(width).triangularView<Eigen::Lower>().transpose().solveInPlace(yj);
    }
  }

  int m_n = 0;
  std::vector<int> m_first_column{0}, m_first_row{0}, m_first_value{0}, m_row_indices, m_permutation;
  std::vector<int> m_supernode_of; // the supernode of every (permuted) column
  // Where a stored entry of the upper triangle (its index among the stored entries) goes in
  // its supernode's block; m_first_entry[j] is the first of supernode j's entries.
  struct Entry
  {
    std::size_t index, position;
  };
  std::vector<Entry> m_entries;
  std::vector<std::size_t> m_first_entry{0};
  Eigen::Index m_stored_entries = 0;
  std::vector<double> m_workspace; // room for a supernode's update and a solve's rows
  std::size_t m_value_count = 0;
  std::unique_ptr<double[]> m_values; // the supernodes' blocks, column-major (from the first factorization)
  double m_flops = 0;
  Eigen::ComputationInfo m_info = Eigen::InvalidInput;
};

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H

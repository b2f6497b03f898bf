// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_SOLVERS_INTERNAL_ANALYSED_SOLVER_POOL_H
#define SHAPE_INTERPOLATION_SOLVERS_INTERNAL_ANALYSED_SOLVER_POOL_H

#include <Eigen/SparseCore>

#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace Shape_interpolation {
namespace internal {

/// A thread-safe pool of sparse solvers that have all run `analyzePattern()` on one
/// sparsity pattern, each with its own matrix of that pattern to fill and factorize.
/// Eigen solvers are neither copyable nor usable from two threads at once; `acquire()`
/// hands out an idle one (analysing a new one, made by the pool's factory, when none is
/// idle) and the returned `Lease` gives it back when destroyed. Moving the pool keeps
/// outstanding leases valid.
/// \tparam Solver a sparse solver with the `analyzePattern()` and `factorize()` of Eigen's.
template <class Solver>
class Analysed_solver_pool
{
  struct Shared;

public:
  /// The sparse matrix type of `Solver`.
  typedef typename Solver::MatrixType Matrix;
  /// Makes an unanalysed solver.
  typedef std::function<std::unique_ptr<Solver>()> Factory;

  /// One analysed solver and its own matrix with the pool's pattern.
  struct Entry
  {
    /// The matrix to fill with values and factorize (its pattern must not change).
    Matrix matrix;
    /// The solver, analysed on `matrix`'s pattern.
    std::unique_ptr<Solver> solver;
  };

  /// Exclusive use of one entry; gives it back to the pool when destroyed.
  class Lease
  {
  public:
    /// Not copyable: an entry has one user at a time.
    Lease(const Lease&) = delete;
    /// Not copyable: an entry has one user at a time.
    Lease& operator=(const Lease&) = delete;
    /// Takes over the entry of `other`, which then holds none.
    Lease(Lease&& other) noexcept : m_shared(other.m_shared), m_entry(std::move(other.m_entry)) {}
    /// Gives the entry back to the pool (whose idle list has room for it: no allocation).
    ~Lease()
    {
      if(!m_entry)
        return;
      const std::lock_guard<std::mutex> lock(m_shared->mutex);
      m_shared->idle.push_back(std::move(m_entry));
    }
    /// The leased matrix.
    Matrix& matrix() { return m_entry->matrix; }
    /// The leased solver.
    Solver& solver() { return *m_entry->solver; }

  private:
    friend class Analysed_solver_pool;
    Lease(Shared* shared, std::unique_ptr<Entry> entry)
      : m_shared(shared), m_entry(std::move(entry))
    {
    }
    Shared* m_shared;
    std::unique_ptr<Entry> m_entry;
  };

  /// An empty pool; `acquire()` must not be called on it.
  Analysed_solver_pool() = default;

  /// A pool for `pattern` (square; its values are irrelevant), holding one analysed entry,
  /// whose solvers `factory` makes (default-constructed ones when not given).
  explicit Analysed_solver_pool(Matrix pattern, Factory factory = [] { return std::make_unique<Solver>(); })
    : m_shared(new Shared)
  {
    m_shared->pattern = std::move(pattern);
    m_shared->factory = std::move(factory);
    m_shared->idle.push_back(make_entry());
  }

  /// The common sparsity pattern.
  const Matrix& pattern() const { return m_shared->pattern; }

  /// Number of entries currently idle in the pool.
  std::size_t number_of_idle_entries() const
  {
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    return m_shared->idle.size();
  }

  /// An idle entry, or a newly analysed one if none is idle. Safe to call concurrently.
  Lease acquire() const
  {
    {
      const std::lock_guard<std::mutex> lock(m_shared->mutex);
      if(!m_shared->idle.empty())
      {
        std::unique_ptr<Entry> entry = std::move(m_shared->idle.back());
        m_shared->idle.pop_back();
        return Lease(m_shared.get(), std::move(entry));
      }
    }
    return Lease(m_shared.get(), make_entry());
  }

private:
  struct Shared
  {
    Matrix pattern;
    Factory factory;
    std::mutex mutex;
    std::vector<std::unique_ptr<Entry> > idle;
    std::size_t entries = 0; // idle or leased
  };

  // A new analysed entry, with room reserved for it in the idle list.
  std::unique_ptr<Entry> make_entry() const
  {
    std::unique_ptr<Entry> entry(new Entry);
    entry->matrix = m_shared->pattern;
    entry->solver = m_shared->factory();
    entry->solver->analyzePattern(entry->matrix);
    const std::lock_guard<std::mutex> lock(m_shared->mutex);
    m_shared->idle.reserve(++m_shared->entries);
    return entry;
  }

  std::unique_ptr<Shared> m_shared;
};

} // namespace internal
} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_SOLVERS_INTERNAL_ANALYSED_SOLVER_POOL_H

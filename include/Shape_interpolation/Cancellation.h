// SPDX-License-Identifier: LGPL-3.0-or-later
// Copyright (c) 2026 Shape_interpolation contributors

#ifndef SHAPE_INTERPOLATION_CANCELLATION_H
#define SHAPE_INTERPOLATION_CANCELLATION_H

/// \file Cancellation.h
/// Stopping long computations on request: `Cancellation_scope`, `Cancellation_token`, the
/// checkpoint `throw_if_cancelled()` and the exception `Cancelled`.

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace Shape_interpolation {

/// \ingroup PkgShapeInterpolationRef
/// A request to stop that any thread may make: `request()` sets it, calling the token
/// tells whether it is set. Pass it to a `Cancellation_scope` (by `std::ref`, the scope
/// copies what it is given) to cancel the computations of another thread, for example of a
/// worker thread from a user interface.
class Cancellation_token
{
public:
  /// Asks the computations that watch this token to stop.
  void request() noexcept { m_requested.store(true, std::memory_order_relaxed); }
  /// Withdraws the request, for the next computation.
  void reset() noexcept { m_requested.store(false, std::memory_order_relaxed); }
  /// Whether a request was made (and not withdrawn).
  bool is_requested() const noexcept { return m_requested.load(std::memory_order_relaxed); }
  /// The same as `is_requested()`: a token is the predicate of a `Cancellation_scope`.
  bool operator()() const noexcept { return is_requested(); }

private:
  std::atomic<bool> m_requested{false};
};

/// \ingroup PkgShapeInterpolationRef
/// Thrown by a computation that stopped because a `Cancellation_scope` asked it to.
class Cancelled : public std::runtime_error
{
public:
  /// Constructs the exception with a message naming what stopped.
  explicit Cancelled(const std::string& what) : std::runtime_error(what) {}
};

namespace internal {

// The scope that the checks of the current thread ask (null for none).
struct Cancellation_state
{
  std::function<bool()> requested;
  std::thread::id owner;
  std::atomic<bool> cancelled{false};
  Cancellation_state* enclosing = nullptr;
};

inline thread_local Cancellation_state* current_cancellation = nullptr;

/// Makes the scopes of another thread those of the current one while it exists: the tasks
/// of a parallel loop check the scopes of the thread that started the loop.
class Adopted_cancellation
{
public:
  explicit Adopted_cancellation(Cancellation_state* scopes) : m_saved(current_cancellation)
  {
    current_cancellation = scopes;
  }
  ~Adopted_cancellation() { current_cancellation = m_saved; }
  Adopted_cancellation(const Adopted_cancellation&) = delete;
  Adopted_cancellation& operator=(const Adopted_cancellation&) = delete;

private:
  Cancellation_state* m_saved;
};

} // namespace internal

/// \ingroup PkgShapeInterpolationRef
/// A checkpoint: throws `Cancelled` when a `Cancellation_scope` of the current thread (or of
/// the thread whose parallel loop runs this task) asks to stop. The library's computations
/// call it at their checkpoints; a program calls it in its own long loops. A scope's
/// predicate is called only on the thread that made it; other threads see its answer at
/// their next check.
inline void throw_if_cancelled()
{
  for(internal::Cancellation_state* s = internal::current_cancellation; s != nullptr; s = s->enclosing)
  {
    if(!s->cancelled.load(std::memory_order_relaxed) && s->owner == std::this_thread::get_id() && s->requested())
      s->cancelled.store(true, std::memory_order_relaxed);
    if(s->cancelled.load(std::memory_order_relaxed))
      throw Cancelled("the computation was cancelled");
  }
}

/// \ingroup PkgShapeInterpolationRef
/// While a scope exists, the long computations that the thread which made it starts (the
/// constructor of `Multiscale_interpolation`, its frames, paths and their frames, the
/// cursor's moves, jumps and `settle()`, the refinement policies of the library, `read_pose()`
/// and the glTF writer) ask
/// `requested()` at their checkpoints and throw `Cancelled` once it returns true.
///
/// The checkpoints are the steps of the pipeline's loops (a leaf, a node, a frame, a sample
/// of a path), every iteration of the refinements and every factorization's end, so that a
/// computation stops within a few of them: about the time of one sparse factorization of
/// the mesh. `requested()` is called only on the thread that made the scope (the worker
/// threads of the library's parallel loops see its answer at their next checkpoint), so it
/// needs no synchronisation of its own; a computation running in another thread is
/// cancelled through a `Cancellation_token` that the scope watches and the other thread
/// sets. Scopes nest: the computations stop when any enclosing scope asks.
///
/// A cancelled call leaves its objects as they were before it (a cursor keeps its frame,
/// a path or interpolation under construction is not made) and writes no file.
class Cancellation_scope
{
public:
  /// A scope that asks `requested` (a callable with no argument returning whether to stop,
  /// such as a `std::ref` to a `Cancellation_token`).
  explicit Cancellation_scope(std::function<bool()> requested)
  {
    m_state.requested = std::move(requested);
    m_state.owner = std::this_thread::get_id();
    m_state.enclosing = internal::current_cancellation;
    internal::current_cancellation = &m_state;
  }
  /// Ends the scope: the enclosing one, if any, applies again.
  ~Cancellation_scope() { internal::current_cancellation = m_state.enclosing; }
  Cancellation_scope(const Cancellation_scope&) = delete;
  Cancellation_scope& operator=(const Cancellation_scope&) = delete;

private:
  internal::Cancellation_state m_state;
};

} // namespace Shape_interpolation

#endif // SHAPE_INTERPOLATION_CANCELLATION_H

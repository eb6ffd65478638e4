#pragma once
// A minimal parallel-for over independent work units. Each unit writes only its own output slot, so
// the result is the same whatever the thread count or the order in which units finish.
#include <cstddef>
#include <functional>

namespace explore {

/// Number of worker threads to use: `requested` if > 0, else the hardware concurrency (at least 1).
int resolve_threads(int requested);

/// Calls fn(i) for every i in [0, n) on `threads` threads. `on_done(done_count)` (optional) is called
/// under a lock after each unit, for progress display. The first exception thrown by a unit is
/// rethrown after all threads have stopped; remaining units are skipped.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn,
                  const std::function<void(std::size_t)>& on_done = {});

}  // namespace explore

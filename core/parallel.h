// One parallel loop for supportbench::core and the layers above it: plain std::thread (the core
// stays free of TBB), indices claimed in increasing order, and results that do not depend on
// the thread count or on scheduling.
#pragma once

#include <cstddef>
#include <functional>

namespace supportbench {

// Runs body(i) for the indices i in [begin, end) on up to `threads` threads (0: one per core;
// never more threads than indices; the calling thread is one of them). Indices are claimed in
// increasing order, each by one thread.
//  * body returns false to stop: no index above the smallest one that returned false or threw
//    is started, and every index below it runs.
//  * When all started calls have ended, the loop rethrows the exception of that smallest index
//    if it threw (calls above it that happened to start may also have thrown: those are
//    dropped), so what the caller sees does not depend on the thread count or on scheduling.
//  * A thread that cannot be created (std::system_error, std::bad_alloc) is done without: the
//    threads that exist do its share.
// @pre threads >= 0.
void ParallelFor(std::size_t begin, std::size_t end, int threads,
                 const std::function<bool(std::size_t)>& body);

// The same for a body that never stops the loop early (it may still throw).
void ParallelForEach(std::size_t begin, std::size_t end, int threads,
                     const std::function<void(std::size_t)>& body);

}  // namespace supportbench

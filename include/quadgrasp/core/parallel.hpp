// Runs fn(i) for i in [0, count) on up to `jobs` threads (the calling one among them).
// Results are the caller's to place by index, so they do not depend on the thread count or
// on which thread ran which index. If calls throw, the exception of the lowest index that
// threw is rethrown after every thread has finished (the one a loop in index order would
// have met first, among those run).
#pragma once

#include <cstddef>
#include <functional>

namespace quadgrasp {

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& fn);

}  // namespace quadgrasp

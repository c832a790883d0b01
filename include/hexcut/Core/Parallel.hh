#pragma once
/// \file Parallel.hh
/// One parallel loop for hexcut's independent per-entity work (quality of every hex, depth of
/// every node). Each index writes only its own result, so the outcome is the same for any
/// thread count. oneTBB when built with HEXCUT_WITH_TBB, a plain loop otherwise.
#include <cstddef>
#ifdef HEXCUT_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace hexcut {

template <class F>
void parallel_for(std::size_t _n, F&& _f) {
#ifdef HEXCUT_WITH_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, _n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) _f(i);
  });
#else
  for (std::size_t i = 0; i < _n; ++i) _f(i);
#endif
}

} // namespace hexcut

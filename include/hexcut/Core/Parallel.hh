#pragma once
/// \file Parallel.hh
/// One parallel loop for hexcut's independent per-entity work (quality of every hex, depth of
/// every node). Each index writes only its own result, so the outcome is the same for any
/// thread count. oneTBB when built with HEXCUT_WITH_TBB, a plain loop otherwise.
#include <algorithm>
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

/// The same over fixed blocks [b, e) of `_block` indices: for work where each index helps the
/// next (a closest-point query started from the previous answer). The blocks do not depend on
/// the thread count, so neither does the result.
template <class F>
void parallel_blocks(std::size_t _n, std::size_t _block, F&& _f) {
  const std::size_t nb = (_n + _block - 1) / _block;
  parallel_for(nb, [&](std::size_t b) { _f(b * _block, std::min(_n, (b + 1) * _block)); });
}

} // namespace hexcut

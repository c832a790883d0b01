#pragma once
/// \file WorkAccount.hh
/// The work bound of one cut, in hex evaluations (see CutOptions::work_per_node).
#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace hexcut {

/// The work account of one cut (CutOptions::work_per_node): the smoothing and the relaxation
/// draw hex evaluations from it. `left` is SIZE_MAX while unbounded.
struct WorkAccount {
  std::size_t left = SIZE_MAX;
  bool exhausted() const { return left == 0; }
  /// a smoothing's evaluation bound: its own (0: none), within what is left
  std::size_t bound(std::size_t _own) const {
    if (left == SIZE_MAX) return _own;
    const std::size_t l = std::max<std::size_t>(left, 1);
    return _own ? std::min(_own, l) : l;
  }
  void spend(std::size_t _evaluations) {
    if (left != SIZE_MAX) left -= std::min(left, _evaluations);
  }
};

}  // namespace hexcut

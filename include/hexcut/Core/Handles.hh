#pragma once
/// \file Handles.hh
/// Typed handles (OpenVolumeMesh vocabulary): a VertexHandle cannot be passed where a
/// CellHandle is expected. A handle is an index; -1 is invalid.
#include <cstddef>
#include <functional>

namespace hexcut {

struct VertexTag {};
struct EdgeTag {};
struct FaceTag {};
struct CellTag {};

template <class Tag>
class HandleT {
public:
  using tag = Tag;
  constexpr HandleT() = default;
  constexpr explicit HandleT(int _idx) : idx_(_idx) {}
  constexpr int idx() const { return idx_; }
  constexpr bool is_valid() const { return idx_ >= 0; }
  constexpr void invalidate() { idx_ = -1; }
  constexpr bool operator==(const HandleT& _o) const { return idx_ == _o.idx_; }
  constexpr bool operator!=(const HandleT& _o) const { return idx_ != _o.idx_; }
  constexpr bool operator<(const HandleT& _o) const { return idx_ < _o.idx_; }

private:
  int idx_ = -1;
};

using VertexHandle = HandleT<VertexTag>;
using EdgeHandle = HandleT<EdgeTag>;
using FaceHandle = HandleT<FaceTag>;
using CellHandle = HandleT<CellTag>;
using VH = VertexHandle;
using EH = EdgeHandle;
using FH = FaceHandle;
using CH = CellHandle;

} // namespace hexcut

template <class Tag>
struct std::hash<hexcut::HandleT<Tag>> {
  std::size_t operator()(const hexcut::HandleT<Tag>& _h) const noexcept { return std::hash<int>()(_h.idx()); }
};

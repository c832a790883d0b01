#pragma once
/// \file ScopedProperty.hh
/// A property that lives as long as a stage needs it (OpenMesh's makeTemporaryProperty idea):
/// added on construction, removed on destruction, and meanwhile kept aligned with the entities
/// by the mesh itself -- grown when nodes or hexes are added, compacted by garbage collection --
/// so stage state never needs remapping by hand after deletion. Its name starts "hexcut:", so
/// no writer exports it.
#include <hexcut/Core/Properties.hh>
#include <string>
#include <utility>
#include <vector>

namespace hexcut {

template <class T, class Tag, class Mesh>
class ScopedPropertyT {
public:
  ScopedPropertyT(Mesh& _m, const std::string& _name, const T& _default = T())
      : m_(&_m), h_(add(_m, "hexcut:" + _name, _default)) {}
  ~ScopedPropertyT() { if (m_) m_->remove_property(h_); }
  ScopedPropertyT(const ScopedPropertyT&) = delete;
  ScopedPropertyT& operator=(const ScopedPropertyT&) = delete;
  ScopedPropertyT(ScopedPropertyT&& _o) noexcept : m_(std::exchange(_o.m_, nullptr)), h_(_o.h_) {}
  ScopedPropertyT& operator=(ScopedPropertyT&&) = delete;

  PropertyHandleT<T, Tag> handle() const { return h_; }
  /// The values, one per entity storage index (what the stage algorithms take).
  std::vector<T>& values() { return m_->property(h_); }
  const std::vector<T>& values() const { return m_->property(h_); }
  T& operator[](HandleT<Tag> _h) { return values()[_h.idx()]; }
  const T& operator[](HandleT<Tag> _h) const { return values()[_h.idx()]; }

private:
  static PropertyHandleT<T, Tag> add(Mesh& _m, const std::string& _name, const T& _d) {
    if constexpr (std::is_same_v<Tag, VertexTag>) return _m.template add_vertex_property<T>(_name, _d);
    else return _m.template add_cell_property<T>(_name, _d);
  }
  Mesh* m_;
  PropertyHandleT<T, Tag> h_;
};

template <class T, class Mesh>
using ScopedVertexPropertyT = ScopedPropertyT<T, VertexTag, Mesh>;
template <class T, class Mesh>
using ScopedCellPropertyT = ScopedPropertyT<T, CellTag, Mesh>;

}  // namespace hexcut

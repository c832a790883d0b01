#pragma once
/// \file Properties.hh
/// Dynamic properties (OpenMesh style): named arrays attached to one entity kind, kept aligned
/// with the entities when the mesh grows or is compacted by garbage collection.
#include <hexcut/Core/Handles.hh>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

namespace hexcut {

namespace detail {

class BasePropertyArray {
public:
  explicit BasePropertyArray(std::string _name) : name_(std::move(_name)) {}
  virtual ~BasePropertyArray() = default;
  const std::string& name() const { return name_; }
  virtual void resize(std::size_t _n) = 0;
  /// Keeps entries i with _new_index[i] >= 0, moving them to _new_index[i].
  virtual void compact(const std::vector<int>& _new_index, std::size_t _n_new) = 0;
  virtual const std::type_info& type() const = 0;
  /// Copies entry _from to entry _to (new entities inheriting a neighbour's data).
  virtual void copy(std::size_t _from, std::size_t _to) = 0;
  /// A deep copy (a mesh copied whole, e.g. to cut again from the same input).
  virtual std::unique_ptr<BasePropertyArray> clone() const = 0;
  /// Appends the entries of `_o`, an array of the same type (meshes joined, MeshParts.hh).
  virtual void append(const BasePropertyArray& _o) = 0;
  /// An empty array of the same type, name and default.
  virtual std::unique_ptr<BasePropertyArray> empty_like() const = 0;

private:
  std::string name_;
};

template <class T>
class PropertyArrayT final : public BasePropertyArray {
public:
  PropertyArrayT(std::string _name, T _def, std::size_t _n)
      : BasePropertyArray(std::move(_name)), def_(std::move(_def)), data_(_n, def_) {}
  void resize(std::size_t _n) override { data_.resize(_n, def_); }
  void compact(const std::vector<int>& _new_index, std::size_t _n_new) override {
    std::vector<T> out(_n_new, def_);
    for (std::size_t i = 0; i < _new_index.size() && i < data_.size(); ++i)
      if (_new_index[i] >= 0) out[_new_index[i]] = std::move(data_[i]);
    data_.swap(out);
  }
  const std::type_info& type() const override { return typeid(T); }
  void copy(std::size_t _from, std::size_t _to) override { data_[_to] = data_[_from]; }
  std::unique_ptr<BasePropertyArray> clone() const override { return std::make_unique<PropertyArrayT>(*this); }
  void append(const BasePropertyArray& _o) override {
    const auto& d = static_cast<const PropertyArrayT&>(_o).data_;
    data_.insert(data_.end(), d.begin(), d.end());
  }
  std::unique_ptr<BasePropertyArray> empty_like() const override { return std::make_unique<PropertyArrayT>(name(), def_, 0); }
  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }

private:
  T def_;
  std::vector<T> data_;
};

} // namespace detail

/// A handle to a property of value type T on entities of kind Tag (VertexTag, ..., CellTag).
template <class T, class Tag>
class PropertyHandleT {
public:
  PropertyHandleT() = default;
  explicit PropertyHandleT(int _idx) : idx_(_idx) {}
  int idx() const { return idx_; }
  bool is_valid() const { return idx_ >= 0; }

private:
  int idx_ = -1;
};

template <class T> using VertexPropertyT = PropertyHandleT<T, VertexTag>;
template <class T> using EdgePropertyT = PropertyHandleT<T, EdgeTag>;
template <class T> using FacePropertyT = PropertyHandleT<T, FaceTag>;
template <class T> using CellPropertyT = PropertyHandleT<T, CellTag>;

/// The properties of one entity kind.
class PropertyContainer {
public:
  PropertyContainer() = default;
  PropertyContainer(PropertyContainer&&) = default;
  PropertyContainer& operator=(PropertyContainer&&) = default;
  /// Deep copies: the same handles stay valid in the copy.
  PropertyContainer(const PropertyContainer& _o) {
    for (const auto& p : _o.props_) props_.push_back(p ? p->clone() : nullptr);
  }
  PropertyContainer& operator=(const PropertyContainer& _o) {
    if (this != &_o) { PropertyContainer c(_o); *this = std::move(c); }
    return *this;
  }
  template <class T>
  int add(const std::string& _name, const T& _def, std::size_t _n) {
    for (std::size_t i = 0; i < props_.size(); ++i)
      if (!props_[i]) { props_[i] = std::make_unique<detail::PropertyArrayT<T>>(_name, _def, _n); return int(i); }
    props_.push_back(std::make_unique<detail::PropertyArrayT<T>>(_name, _def, _n));
    return int(props_.size()) - 1;
  }
  template <class T>
  int find(const std::string& _name) const {
    for (std::size_t i = 0; i < props_.size(); ++i)
      if (props_[i] && props_[i]->name() == _name && props_[i]->type() == typeid(T)) return int(i);
    return -1;
  }
  void remove(int _idx) {
    if (_idx >= 0 && std::size_t(_idx) < props_.size()) props_[_idx].reset();
  }
  template <class T>
  std::vector<T>& data(int _idx) { return static_cast<detail::PropertyArrayT<T>&>(*props_.at(_idx)).data(); }
  template <class T>
  const std::vector<T>& data(int _idx) const {
    return static_cast<const detail::PropertyArrayT<T>&>(*props_.at(_idx)).data();
  }
  void resize(std::size_t _n) {
    for (auto& p : props_) if (p) p->resize(_n);
  }
  void compact(const std::vector<int>& _new_index, std::size_t _n_new) {
    for (auto& p : props_) if (p) p->compact(_new_index, _n_new);
  }
  void copy(std::size_t _from, std::size_t _to) {
    for (auto& p : props_) if (p) p->copy(_from, _to);
  }
  /// Names and types of the live properties (for writers that carry data arrays along).
  std::vector<std::pair<std::string, const std::type_info*>> list() const {
    std::vector<std::pair<std::string, const std::type_info*>> out;
    for (auto& p : props_) if (p) out.emplace_back(p->name(), &p->type());
    return out;
  }
  /// Appends `_o`'s entries (`_n_o` of them) to this container's `_n` entries: a property both
  /// have (same name and type) gets `_o`'s values, one only this has its default, and one only
  /// `_o` has is added, its default before.
  void append(const PropertyContainer& _o, std::size_t _n, std::size_t _n_o) {
    std::vector<char> used(_o.props_.size(), 0);
    for (auto& p : props_) {
      if (!p) continue;
      bool found = false;
      for (std::size_t j = 0; j < _o.props_.size() && !found; ++j)
        if (!used[j] && _o.props_[j] && _o.props_[j]->name() == p->name() && _o.props_[j]->type() == p->type()) {
          p->append(*_o.props_[j]);
          used[j] = 1;
          found = true;
        }
      if (!found) p->resize(_n + _n_o);
    }
    for (std::size_t j = 0; j < _o.props_.size(); ++j) {
      if (used[j] || !_o.props_[j]) continue;
      auto q = _o.props_[j]->empty_like();
      q->resize(_n);
      q->append(*_o.props_[j]);
      props_.push_back(std::move(q));
    }
  }
  std::size_t size() const { return props_.size(); }
  bool alive(int _idx) const { return _idx >= 0 && std::size_t(_idx) < props_.size() && props_[_idx]; }
  const std::string& name(int _idx) const { return props_.at(_idx)->name(); }
  const std::type_info& type(int _idx) const { return props_.at(_idx)->type(); }

private:
  std::vector<std::unique_ptr<detail::BasePropertyArray>> props_;
};

} // namespace hexcut

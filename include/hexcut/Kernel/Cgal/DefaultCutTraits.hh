#pragma once
/// \file DefaultCutTraits.hh
/// The default policy bundle: the paper's A* and face matching, scaled Jacobian, weights 3/3,
/// and the CGAL intersection kernel. Lives under Kernel/Cgal because it names the CGAL kernel.
#include <hexcut/Cut/CutTraits.hh>
#include <hexcut/Cut/HexCutterT.hh>
#include <hexcut/Kernel/Cgal/CgalKernelT.hh>

namespace hexcut {

struct DefaultCutTraits : CutTraitsBase {
  template <class Tool> using Kernel = CgalKernelT<Tool>;
};

template <class Mesh = HexMesh, class Traits = DefaultCutTraits>
using HexCutter = HexCutterT<Mesh, Traits>;

} // namespace hexcut

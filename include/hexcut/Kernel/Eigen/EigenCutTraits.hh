#pragma once
/// \file EigenCutTraits.hh
/// A policy bundle without CGAL: the default matching policies and metric with the Eigen-only
/// intersection kernel (EigenKernelT.hh). A translation unit that includes this and not
/// hexcut.hh never compiles CGAL, and a core-only build (HEXCUT_WITH_CGAL=OFF) can cut.
#include <hexcut/Cut/CutTraits.hh>
#include <hexcut/Cut/HexCutterT.hh>
#include <hexcut/Kernel/Eigen/EigenKernelT.hh>

namespace hexcut {

struct EigenCutTraits : CutTraitsBase {
  template <class Tool> using Kernel = EigenKernelT<Tool>;
};

using EigenHexCutter = HexCutterT<HexMesh, EigenCutTraits>;

}  // namespace hexcut

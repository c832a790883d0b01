#pragma once
/// \file hexcut.hh
/// Everything a downstream code needs for a cut with the default (CGAL) policies:
/// the mesh, its readers and writers, tool surfaces, the cutter and its traits.
#include <hexcut/Version.hh>
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/Core/HexMeshT.hh>
#include <hexcut/IO/CutSets.hh>
#include <hexcut/IO/ReadMesh.hh>
#include <hexcut/Kernel/Cgal/DefaultCutTraits.hh>
#include <hexcut/Kernel/Eigen/EigenCutTraits.hh>
#include <hexcut/Quality/ConditionNumber.hh>
#include <hexcut/Quality/InputHexes.hh>
#include <hexcut/Quality/QualityStats.hh>
#include <hexcut/Tool/ReadTool.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <hexcut/Tool/ToolShells.hh>

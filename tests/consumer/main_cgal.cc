// Downstream consumer of an installed hexcut: hexcut::cgal must bring CGAL along.
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>
#if __has_include(<hexcut/Kernel/Cgal/CgalKernelT.hh>)
#include <hexcut/Kernel/Cgal/CgalKernelT.hh>
#endif
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <iostream>

int main() {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const hexcut::MeshData d = hexcut::make_grid(1, 1, 1);
  const auto& p = d.points;
  const auto o = CGAL::orientation(K::Point_3(p[0].x(), p[0].y(), p[0].z()), K::Point_3(p[1].x(), p[1].y(), p[1].z()),
                                   K::Point_3(p[3].x(), p[3].y(), p[3].z()), K::Point_3(p[4].x(), p[4].y(), p[4].z()));
  std::cout << "orientation " << int(o) << std::endl;
  return o == CGAL::NEGATIVE || o == CGAL::POSITIVE ? 0 : 1;
}

// Downstream consumer of an installed hexcut: core target only.
#include <hexcut/Core/Generators.hh>
#include <hexcut/Core/HexMeshIO.hh>

#include <iostream>

int main() {
  const hexcut::HexMesh m = hexcut::to_mesh(hexcut::make_grid(2, 3, 4));
  // (nx+1) ny nz + nx (ny+1) nz + nx ny (nz+1) = 36 + 32 + 30
  std::cout << "n_cells " << m.n_cells() << " n_faces " << m.n_faces() << std::endl;
  return m.n_cells() == 24 && m.n_faces() == 98 ? 0 : 1;
}

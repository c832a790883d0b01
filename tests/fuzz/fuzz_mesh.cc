// libFuzzer target for the hex-mesh readers: legacy VTK, VTK XML, gmsh MSH and Abaqus INP, chosen
// by the first byte (odd: MSH; even with bit 1 set: INP; 'X': VTU; otherwise VTK), then the
// topology build the CLI runs on what they return.
//
// A reader may refuse an input only with hexcut::Error (the CLI turns it into exit 2 and one
// line); anything else that escapes, a crash, a hang or an over-read is a bug.
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/IO/ReadINP.hh>
#include <hexcut/IO/ReadMSH.hh>
#include <hexcut/IO/ReadVTK.hh>
#include <hexcut/IO/ReadVTU.hh>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* _data, std::size_t _size) {
  if (_size == 0) return 0;
  const bool msh = _data[0] & 1, inp = !msh && (_data[0] & 2), vtu = _data[0] == 'X';
  const std::string buf(reinterpret_cast<const char*>(_data) + 1, _size - 1);
  try {
    hexcut::MeshData d = msh ? hexcut::read_msh_data("fuzz.msh", buf)
                         : inp ? hexcut::read_inp_data("fuzz.inp", buf)
                         : vtu ? hexcut::read_vtu_data("fuzz.vtu", buf)
                               : hexcut::read_vtk_data("fuzz.vtk", buf);
    hexcut::HexMesh m = hexcut::to_mesh(std::move(d));
    (void)m.n_cells();
  } catch (const hexcut::Error&) {
  }
  return 0;
}

// libFuzzer target for the VTK XML (.vtu) reader and the topology build the CLI runs on what it
// returns: the whole input is the file.
//
// A refusal must be a hexcut::Error; anything else that escapes, a crash, a hang or an
// over-read is a bug.
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/IO/ReadVTU.hh>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* _data, std::size_t _size) {
  const std::string buf(reinterpret_cast<const char*>(_data), _size);
  try {
    hexcut::MeshData d = hexcut::read_vtu_data("fuzz.vtu", buf);
    hexcut::HexMesh m = hexcut::to_mesh(std::move(d));
    (void)m.n_cells();
  } catch (const hexcut::Error&) {
  }
  return 0;
}

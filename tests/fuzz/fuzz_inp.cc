// libFuzzer target for the Abaqus/CalculiX deck reader and the topology build the CLI runs on
// what it returns. The input is the deck; what follows a line "**>>" in it is the file
// "part.inp", the only one its *INCLUDE lines may name (any other is refused, as a name outside
// the deck's folder is), so includes, their nesting and their cycles are fuzzed too.
//
// A refusal must be a hexcut::Error; anything else that escapes, a crash, a hang or memory out
// of proportion to the input is a bug.
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/IO/ReadINP.hh>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* _data, std::size_t _size) {
  const std::string all(reinterpret_cast<const char*>(_data), _size);
  const std::size_t cut = all.find("\n**>>\n");
  const std::string deck = all.substr(0, cut), part = cut == std::string::npos ? std::string() : all.substr(cut + 6);
  const hexcut::InpIncludeReader include = [&](const std::string& _input) {
    if (_input != "part.inp") throw hexcut::IoError(_input, "", "outside the deck's folder; refused");
    return hexcut::InpInclude{"part.inp", part};
  };
  try {
    hexcut::MeshData d = hexcut::read_inp_data("fuzz.inp", deck, include);
    hexcut::HexMesh m = hexcut::to_mesh(std::move(d));
    (void)m.n_cells();
  } catch (const hexcut::Error&) {
  }
  return 0;
}

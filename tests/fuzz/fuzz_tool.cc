// libFuzzer target for the tool-surface reader (OpenMesh behind the project's own header and
// count checks) and the tool check the cut runs: the first byte picks the format (STL, OFF,
// OBJ, PLY), the rest is the file.
//
// Refusals must be hexcut::Error; anything else that escapes, a crash or a hang is a bug.
#include <hexcut/Tool/ReadTool.hh>
#include <hexcut/Tool/ToolCheck.hh>
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* _data, std::size_t _size) {
  if (_size == 0) return 0;
  static const char* const names[4] = {"fuzz.stl", "fuzz.off", "fuzz.obj", "fuzz.ply"};
  const std::string buf(reinterpret_cast<const char*>(_data) + 1, _size - 1);
  try {
    hexcut::ToolMesh t = hexcut::read_tool_data(names[_data[0] & 3], buf);
    hexcut::check_tool(t, names[_data[0] & 3]);
  } catch (const hexcut::Error&) {
  }
  return 0;
}

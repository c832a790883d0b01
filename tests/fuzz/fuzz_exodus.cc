// libFuzzer target for the Exodus II reader (netCDF classic and netCDF-4/HDF5) and the topology
// build the CLI runs on what it returns. The reader opens files by name (netCDF does), so each
// input is written to one scratch file of this process first, then read from there.
//
// A refusal must be a hexcut::Error (the CLI turns it into exit 2 and one line); anything else
// that escapes, a crash, a hang, a leak or memory out of proportion to the input is a bug.
#include <hexcut/Core/HexMeshIO.hh>
#include <hexcut/IO/ReadExodus.hh>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace {
/// The process's scratch file (in TMPDIR, else /tmp), removed at exit.
const std::string& scratch_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string p = std::string(dir && *dir ? dir : "/tmp") + "/hexcut_fuzz_exodus_XXXXXX";
    const int fd = ::mkstemp(&p[0]);
    if (fd < 0) { std::perror("fuzz_exodus: mkstemp"); std::abort(); }
    ::close(fd);
    static std::string keep = p;
    std::atexit([] { ::unlink(keep.c_str()); });
    return p;
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* _data, std::size_t _size) {
  const std::string& path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) { std::perror("fuzz_exodus: scratch file"); std::abort(); }
  const bool written = std::fwrite(_data, 1, _size, f) == _size;
  if (std::fclose(f) != 0 || !written) { std::perror("fuzz_exodus: scratch file"); std::abort(); }
  try {
    hexcut::MeshData d = hexcut::read_exodus(path);
    hexcut::HexMesh m = hexcut::to_mesh(std::move(d));
    (void)m.n_cells();
  } catch (const hexcut::Error&) {
  }
  return 0;
}

#pragma once
/// \file Memory.hh
/// The process's peak resident memory so far (Linux: VmHWM of /proc/self/status), for the cut
/// report's per-stage memory figures. 0 where the platform does not say.
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace hexcut {

inline std::size_t peak_rss_bytes() {
  std::size_t kb = 0;
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, "VmHWM:", 6) == 0) { std::sscanf(line + 6, "%zu", &kb); break; }
    std::fclose(f);
  }
  return kb * 1024;
}

}  // namespace hexcut

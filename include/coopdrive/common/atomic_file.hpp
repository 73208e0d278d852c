#pragma once
// Writing a report so that a reader never sees half of it: a temporary file
// next to it, then a rename (atomic on one file system).

// STL
#include <cstdio>
#include <fstream>
#include <string>

namespace coopdrive {
namespace common {

/// Writes `text` to `path` via `path`.tmp and a rename. @return false if it could not.
inline bool writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    f.flush();
    if (!f) return false;
  }
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace common
}  // namespace coopdrive

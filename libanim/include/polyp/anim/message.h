#pragma once
/// Building error messages (GCC 12 has no std::format): message("part '", name, "' has ", n).

#include <sstream>
#include <string>

namespace polyp::anim {

template <class... Args>
std::string message(const Args&... args) {
  std::ostringstream out;
  (out << ... << args);
  return out.str();
}

}  // namespace polyp::anim

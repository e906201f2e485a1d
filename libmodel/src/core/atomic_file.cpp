#include "polyp/model/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "polyp/anim/message.h"
#include "polyp/anim/types.h"

namespace polyp::model {

using anim::Error;
using anim::message;

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  std::string hidden = ".";  // built piecewise: GCC 12 -O3 warns falsely (-Wrestrict) on "." + string
  hidden += path.filename().string();
  hidden += ".XXXXXX";
  std::string pattern = (folder / hidden).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    throw Error(message("cannot write ", path.string(), ": ", std::strerror(errno)));
  }
  auto fail = [&](const char* what) {
    const int saved = errno;
    ::close(fd);
    ::unlink(pattern.c_str());
    throw Error(message("cannot write ", path.string(), ": ", what, ": ", std::strerror(saved)));
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write");
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail("chmod");
  if (::fsync(fd) != 0) fail("sync");
  if (::close(fd) != 0) {
    ::unlink(pattern.c_str());
    throw Error(message("cannot write ", path.string(), ": close: ", std::strerror(errno)));
  }
  if (::rename(pattern.c_str(), path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(pattern.c_str());
    throw Error(message("cannot write ", path.string(), ": ", std::strerror(saved)));
  }
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(message("cannot open ", path.string(), ": ", std::strerror(errno)));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw Error(message("cannot read ", path.string()));
  return bytes.str();
}

}  // namespace polyp::model

// Temporary files by mkostemp: a name nobody else holds, opened
// close-on-exec so that no child inherits the descriptor while it is written.
#include "interpreter/os/temp_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

namespace clyde::interp::posix {
namespace {

std::string temp_dir() {
  const char* t = std::getenv("TMPDIR");
  std::error_code ec;
  auto dir = std::filesystem::absolute(t && *t ? t : "/tmp", ec);
  return ec ? std::string("/tmp") : dir.string();
}

}  // namespace

TempFile::TempFile(TempFile&& o) noexcept : path_(std::move(o.path_)) { o.path_.clear(); }

TempFile& TempFile::operator=(TempFile&& o) noexcept {
  if (this != &o) {
    remove();
    path_ = std::move(o.path_);
    o.path_.clear();
  }
  return *this;
}

std::string TempFile::create(std::string_view stem, std::string_view content) {
  const std::string dir = temp_dir();
  std::string name = dir + "/clyde-" + std::string(stem) + "-XXXXXX";
  int fd = mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0)
    return "cannot create a temporary file in '" + dir + "': " + std::strerror(errno);
  path_ = name;
  for (size_t done = 0; done < content.size();) {
    ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = errno;
      ::close(fd);
      return "cannot write the temporary file '" + path_ + "': " + std::strerror(e);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0)
    return "cannot write the temporary file '" + path_ + "': " + std::strerror(errno);
  return "";
}

void TempFile::remove() {
  if (!path_.empty()) ::unlink(path_.c_str());
  path_.clear();
}

}  // namespace clyde::interp::posix

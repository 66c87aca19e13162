// A temporary file that goes with the object: made fresh in $TMPDIR (else
// /tmp) with the bytes it is to hold, for a program that is given its name.
#pragma once

#include <string>
#include <string_view>

namespace clyde::interp::posix {

class TempFile {
 public:
  TempFile() = default;
  TempFile(TempFile&& o) noexcept;
  TempFile& operator=(TempFile&& o) noexcept;
  ~TempFile() { remove(); }

  // Creates a fresh file clyde-<stem>-XXXXXX holding `content`; "" or why not.
  std::string create(std::string_view stem, std::string_view content);
  const std::string& path() const { return path_; }

 private:
  void remove();
  std::string path_;
};

}  // namespace clyde::interp::posix

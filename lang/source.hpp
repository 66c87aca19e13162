// A named piece of text (a file, a command line, a REPL stream) and the
// mapping from byte offsets to line and column that diagnostics need.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace clyde {

struct LineColumn {
  int line = 1;    // 1-based, counting from Source::first_line
  int column = 1;  // 1-based, in bytes
};

class Source {
 public:
  // `first_line` lets a stream of commands (stdin, the REPL) number the line
  // it holds as it appears in the stream, not as line 1.
  Source(std::string name, std::string text, int first_line = 1);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  int first_line() const { return first_line_; }

  LineColumn locate(uint32_t offset) const;
  // The line containing `offset`, without its line terminator.
  std::string_view line_text(uint32_t offset) const;

 private:
  std::string name_;
  std::string text_;
  int first_line_;
  std::vector<uint32_t> line_starts_;
};

using SourcePtr = std::shared_ptr<const Source>;

// Reads a file; returns nullptr and fills `error` when it cannot.
SourcePtr read_source_file(const std::string& path, std::string& error);

}  // namespace clyde

// Errors and notes about user input, each pinned to a place in a Source,
// printed as "file:line:col: error: message", the source line and a caret.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "lang/source.hpp"

namespace clyde {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourcePtr source;       // may be null for errors with no place
  uint32_t offset = 0;    // byte offset of the caret in source
  uint32_t length = 1;    // bytes underlined (at least the caret)
  std::string message;
  std::vector<Diagnostic> notes;  // printed after the main diagnostic
};

// Accumulates diagnostics so that a whole file can be checked at once.
class Diagnostics {
 public:
  Diagnostic& error(SourcePtr source, uint32_t offset, std::string message,
                    uint32_t length = 1);
  Diagnostic& note(Diagnostic& of, SourcePtr source, uint32_t offset,
                   std::string message, uint32_t length = 1);
  void add(Diagnostic d) { all_.push_back(std::move(d)); }
  void append(const Diagnostics& other);

  bool has_errors() const;
  bool empty() const { return all_.empty(); }
  size_t size() const { return all_.size(); }
  const std::vector<Diagnostic>& all() const { return all_; }
  void clear() { all_.clear(); }
  // Orders the diagnostics by file and position (stable), so that a file's
  // errors read from top to bottom whichever check found them.
  void sort_by_place();

 private:
  std::vector<Diagnostic> all_;
};

// "file:line:col: error: message\n  source line\n  ^~~~\n"
void print(std::ostream& out, const Diagnostic& d);
void print(std::ostream& out, const Diagnostics& ds);
std::string to_string(const Diagnostic& d);
// "file:line" or "file:line:col" of a place, for messages naming other places.
std::string place(const Source& source, uint32_t offset, bool with_column = false);

// An error thrown through layers that cannot return diagnostics (commands).
struct UserError {
  Diagnostics diagnostics;
};

}  // namespace clyde

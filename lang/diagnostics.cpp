#include "lang/diagnostics.hpp"

#include <algorithm>
#include <sstream>

namespace clyde {

Diagnostic& Diagnostics::error(SourcePtr source, uint32_t offset,
                               std::string message, uint32_t length) {
  all_.push_back({Severity::Error, std::move(source), offset, length,
                  std::move(message), {}});
  return all_.back();
}

Diagnostic& Diagnostics::note(Diagnostic& of, SourcePtr source, uint32_t offset,
                              std::string message, uint32_t length) {
  of.notes.push_back({Severity::Note, std::move(source), offset, length,
                      std::move(message), {}});
  return of.notes.back();
}

void Diagnostics::append(const Diagnostics& other) {
  all_.insert(all_.end(), other.all_.begin(), other.all_.end());
}

void Diagnostics::sort_by_place() {
  // Files keep the order in which they first appear.
  std::vector<const Source*> files;
  auto rank = [&](const Diagnostic& d) {
    const Source* f = d.source.get();
    auto it = std::find(files.begin(), files.end(), f);
    if (it != files.end()) return static_cast<size_t>(it - files.begin());
    files.push_back(f);
    return files.size() - 1;
  };
  for (const Diagnostic& d : all_) rank(d);
  std::stable_sort(all_.begin(), all_.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    const size_t ra = rank(a), rb = rank(b);
    return ra != rb ? ra < rb : a.offset < b.offset;
  });
}

bool Diagnostics::has_errors() const {
  return std::any_of(all_.begin(), all_.end(), [](const Diagnostic& d) {
    return d.severity == Severity::Error;
  });
}

static const char* label(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

std::string place(const Source& source, uint32_t offset, bool with_column) {
  const LineColumn lc = source.locate(offset);
  // Appended piece by piece: g++ 12 at -O3 warns (-Wrestrict, a false
  // positive) on `name + ":" + ...`.
  std::string s = source.name();
  s += ':';
  s += std::to_string(lc.line);
  if (with_column) {
    s += ':';
    s += std::to_string(lc.column);
  }
  return s;
}

// Control bytes and tabs would misplace the caret; show them as spaces.
static std::string printable(std::string_view line) {
  std::string s(line);
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  return s;
}

void print(std::ostream& out, const Diagnostic& d) {
  if (d.source) {
    out << place(*d.source, d.offset, true) << ": ";
  }
  out << label(d.severity) << ": " << d.message << '\n';
  if (d.source) {
    const std::string_view line = d.source->line_text(d.offset);
    const LineColumn lc = d.source->locate(d.offset);
    // Very long lines (binary input, minified text) are cut around the caret.
    size_t from = 0;
    size_t col = static_cast<size_t>(lc.column - 1);
    if (col > 100) from = col - 60;
    std::string shown = printable(line.substr(std::min(from, line.size()), 160));
    out << "  " << (from ? "..." : "") << shown << '\n';
    size_t length = std::max<uint32_t>(1, d.length);
    length = std::min(length, shown.size() > col - from ? shown.size() - (col - from) : 1);
    out << "  " << (from ? "   " : "") << std::string(col - from, ' ') << '^'
        << std::string(length > 1 ? length - 1 : 0, '~') << '\n';
  }
  for (const Diagnostic& n : d.notes) print(out, n);
}

void print(std::ostream& out, const Diagnostics& ds) {
  for (const Diagnostic& d : ds.all()) print(out, d);
}

std::string to_string(const Diagnostic& d) {
  std::ostringstream s;
  print(s, d);
  return s.str();
}

}  // namespace clyde

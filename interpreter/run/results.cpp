#include "interpreter/run/results.hpp"

#include "interpreter/text/number_format.hpp"
#include "lang/ast.hpp"

namespace clyde::interp {

int Results::column_of(std::string_view name) const {
  const std::string key = ast::lower(name);
  for (size_t i = 0; i < names.size(); ++i)
    if (ast::lower(names[i]) == key) return static_cast<int>(i);
  if (key == ast::lower(time_name)) return kTimeColumn;
  for (const std::string& alias : time_aliases)
    if (key == ast::lower(alias)) return kTimeColumn;
  return -1;
}

namespace {

template <typename Row>
void write_rows(std::ostream& out, const Results& r, const std::vector<int>& columns,
                char sep, Row&& header) {
  std::vector<int> cols = columns;
  if (cols.empty())
    for (size_t i = 0; i < r.columns(); ++i) cols.push_back(static_cast<int>(i));
  header(cols);
  std::string line;
  for (size_t row = 0; row < r.rows(); ++row) {
    line = format_full(r.time[row]);
    for (int c : cols) {
      line += sep;
      line += format_full(r.at(row, static_cast<size_t>(c)));
    }
    line += '\n';
    out << line;
  }
}

}  // namespace

void write_csv(std::ostream& out, const Results& r, const std::vector<int>& columns) {
  write_rows(out, r, columns, ',', [&](const std::vector<int>& cols) {
    out << r.time_name;
    for (int c : cols) out << ',' << r.names[static_cast<size_t>(c)];
    out << '\n';
  });
}

void write_simnon(std::ostream& out, const Results& r, const std::vector<int>& columns) {
  write_rows(out, r, columns, ' ', [&](const std::vector<int>& cols) {
    out << "\" " << r.time_name;
    for (int c : cols) out << ' ' << r.names[static_cast<size_t>(c)];
    out << '\n';
  });
}

}  // namespace clyde::interp

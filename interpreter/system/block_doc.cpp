#include "interpreter/system/block_doc.hpp"

#include "interpreter/text/number_format.hpp"
#include "interpreter/text/terminal_markdown.hpp"

#include <algorithm>
#include <cctype>

#include "interpreter/system/parameter_range.hpp"

namespace clyde::interp {
namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_word(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; }

// The runs of digits in `name` ("M_1_2": 1, 2) and the name with each
// replaced by '#'.
std::pair<std::string, std::vector<std::string>> numbered(const std::string& name) {
  std::string pattern;
  std::vector<std::string> numbers;
  for (size_t i = 0; i < name.size();) {
    if (!is_digit(name[i])) {
      pattern += name[i++];
      continue;
    }
    size_t j = i;
    while (j < name.size() && is_digit(name[j])) ++j;
    numbers.push_back(name.substr(i, j - i));
    pattern += '#';
    i = j;
  }
  return {pattern, numbers};
}

// `doc` with the whole words among `numbers` replaced by "i": "position of
// joint 2" -> "position of joint i" (but not the 2 of "eq. 2-14").
std::string generic(const std::string& doc, const std::vector<std::string>& numbers) {
  std::string out;
  for (size_t i = 0; i < doc.size();) {
    if (is_digit(doc[i]) && (i == 0 || !is_word(doc[i - 1]))) {
      size_t j = i;
      while (j < doc.size() && is_digit(doc[j])) ++j;
      const std::string word = doc.substr(i, j - i);
      if ((j == doc.size() || !is_word(doc[j])) &&
          std::find(numbers.begin(), numbers.end(), word) != numbers.end()) {
        out += "i";
        i = j;
        continue;
      }
    }
    out += doc[i++];
  }
  return out;
}

// A table being built: rows whose names and descriptions differ only in
// their numbers, and whose other cells are equal (but for the `varying`
// column, whose values are listed), become one.
class TableBuilder {
 public:
  TableBuilder(std::string title, std::vector<std::string> header, int varying = -1)
      : varying_(varying) {
    table_.title = std::move(title);
    table_.header = std::move(header);
  }

  // `cells` after the name, the description last; `numbered_cell`, if not
  // -1, is a cell that is a name numbered as this one (a derivative).
  void add(const std::string& name, std::vector<std::string> cells, int numbered_cell = -1) {
    auto [pattern, numbers] = numbered(name);
    std::vector<std::string> key = cells;
    key.back() = generic(cells.back(), numbers);
    if (numbered_cell >= 0) {
      const auto c = static_cast<size_t>(numbered_cell);
      key[c] = numbered(cells[c]).first;
    }
    if (varying_ >= 0) key[static_cast<size_t>(varying_)].clear();
    key.push_back(pattern);
    if (!numbers.empty())
      for (size_t g = 0; g < groups_.size(); ++g)
        if (groups_[g].key == key) {
          groups_[g].members.push_back({name, std::move(cells)});
          return;
        }
    groups_.push_back({std::move(key), {{name, std::move(cells)}}, numbered_cell});
  }

  DocTable finish() {
    for (const Group& g : groups_) {
      DocTable::Row row;
      const size_t n = g.members.size();
      for (const auto& m : g.members) row.names.push_back(m.first);
      row.cells = g.members[0].second;
      if (n > 1) {
        row.cells.back() = g.key[row.cells.size() - 1];
        if (g.numbered_cell >= 0) {
          const auto c = static_cast<size_t>(g.numbered_cell);
          row.cells[c] = join(g, c);
        }
        if (varying_ >= 0) {
          const size_t v = static_cast<size_t>(varying_);
          bool same = true;
          for (const auto& m : g.members) same = same && m.second[v] == row.cells[v];
          if (!same) row.cells[v] = join(g, v, false);
        }
      }
      table_.rows.push_back(std::move(row));
    }
    return table_;
  }

 private:
  struct Group {
    std::vector<std::string> key;
    std::vector<std::pair<std::string, std::vector<std::string>>> members;
    int numbered_cell;
  };

  // Column `c` of the members: all of them, or the first ... the last.
  static std::string join(const Group& g, size_t c, bool shorten = true) {
    const size_t n = g.members.size();
    if (shorten && n > 3) return g.members[0].second[c] + " ... " + g.members[n - 1].second[c];
    std::string out;
    for (const auto& m : g.members) out += (out.empty() ? "" : " ") + m.second[c];
    return out;
  }

  DocTable table_;
  int varying_;
  std::vector<Group> groups_;
};

std::string or_dash(const std::string& s) { return s.empty() ? "-" : s; }

std::string names_of(const Block& b, const std::vector<int>& vars) {
  size_t inputs = 0;
  for (const BlockVariable& v : b.variables()) inputs += v.kind == BlockVarKind::Input;
  if (inputs > 1 && vars.size() == inputs) return "all inputs";
  std::string out;
  for (int v : vars) out += (out.empty() ? "" : " ") + b.variables()[static_cast<size_t>(v)].name;
  return out.empty() ? "no input" : out;
}

void add_if_any(std::vector<DocTable>& out, TableBuilder& b) {
  DocTable t = b.finish();
  if (!t.rows.empty()) out.push_back(std::move(t));
}

std::string names_text(const std::vector<std::string>& names, bool markdown) {
  auto one = [&](const std::string& n) { return markdown ? "`" + n + "`" : n; };
  if (names.size() > 3) return one(names.front()) + " ... " + one(names.back());
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : " ") + one(n);
  return out;
}

}  // namespace

std::vector<DocTable> block_tables(const Block& block) {
  TableBuilder params("parameters", {"name", "unit", "default", "range", "description"}, 1);
  TableBuilder inputs("inputs", {"name", "unit", "default", "description"}, 1);
  TableBuilder states("states", {"name", "unit", "initial", "derivative", "output", "description"}, 1);
  TableBuilder outputs("outputs", {"name", "unit", "depends on", "description"});
  TableBuilder auxiliaries("auxiliaries", {"name", "unit", "description"});
  TableBuilder discrete("discrete variables", {"name", "unit", "initial", "output", "description"}, 1);
  TableBuilder switches("switching functions", {"name", "unit", "depends on", "description"});
  for (const BlockVariable& v : block.variables()) {
    switch (v.kind) {
      case BlockVarKind::Parameter:
        params.add(v.name, {or_dash(v.unit), format_number(v.value, 10), or_dash(range_text(v.range)), v.doc});
        break;
      case BlockVarKind::Input:
        inputs.add(v.name, {or_dash(v.unit), v.has_value ? format_number(v.value, 10) : "must be connected", v.doc});
        break;
      case BlockVarKind::State:
        states.add(v.name,
                   {or_dash(v.unit), format_number(v.value, 10),
                    block.variables()[static_cast<size_t>(v.paired)].name, v.output ? "yes" : "no", v.doc},
                   2);
        break;
      case BlockVarKind::Output:
        outputs.add(v.name, {or_dash(v.unit), names_of(block, v.depends_on), v.doc});
        break;
      case BlockVarKind::Auxiliary:
        auxiliaries.add(v.name, {or_dash(v.unit), v.doc});
        break;
      case BlockVarKind::Discrete:
        discrete.add(v.name, {or_dash(v.unit), format_number(v.value, 10), v.output ? "yes" : "no", v.doc});
        break;
      case BlockVarKind::Switch:
        switches.add(v.name, {or_dash(v.unit), names_of(block, v.depends_on), v.doc});
        break;
      case BlockVarKind::Derivative:  // shown with its state
      case BlockVarKind::Time:
        break;
    }
  }
  std::vector<DocTable> out;
  for (TableBuilder* b : {&params, &inputs, &states, &discrete, &outputs, &switches, &auxiliaries}) add_if_any(out, *b);
  return out;
}

std::string tables_as_text(const std::vector<DocTable>& tables) {
  std::string out;
  for (const DocTable& t : tables) {
    std::vector<std::vector<std::string>> lines = {t.header};
    for (const DocTable::Row& r : t.rows) {
      lines.push_back({names_text(r.names, false)});
      lines.back().insert(lines.back().end(), r.cells.begin(), r.cells.end());
    }
    std::vector<size_t> width(t.header.size(), 0);
    for (const auto& l : lines)
      for (size_t c = 0; c < l.size(); ++c) width[c] = std::max(width[c], l[c].size());
    out += (out.empty() ? "" : "\n") + t.title + ":\n";
    for (const auto& l : lines) {
      std::string line = " ";
      for (size_t c = 0; c < l.size(); ++c)
        line += " " + l[c] + (c + 1 < l.size() ? std::string(width[c] - l[c].size() + 1, ' ') : "");
      out += line + "\n";
    }
  }
  return out;
}

std::string tables_as_markdown(const std::vector<DocTable>& tables) {
  auto cell = [](std::string s) {
    for (size_t i = s.find('|'); i != std::string::npos; i = s.find('|', i + 2)) s.replace(i, 1, "\\|");
    return s;
  };
  std::string out;
  for (const DocTable& t : tables) {
    out += (out.empty() ? "" : "\n") + std::string("**") + t.title + "**\n\n|";
    for (const std::string& h : t.header) out += " " + h + " |";
    out += "\n|";
    for (size_t c = 0; c < t.header.size(); ++c) out += "---|";
    out += "\n";
    for (const DocTable::Row& r : t.rows) {
      out += "| " + names_text(r.names, true) + " |";
      for (const std::string& c : r.cells) out += " " + cell(c) + " |";
      out += "\n";
    }
  }
  return out;
}

std::unique_ptr<Block> default_instance(const BlockType& type, std::string& error) {
  error.clear();
  std::unique_ptr<Block> b = type.make({}, error);
  if (!b && error.empty()) error = "it cannot be made without arguments";
  return b;
}

std::string block_help(const BlockType& type) {
  std::string out = type.name + " - " + type.summary + "\n";
  if (!type.arguments.empty()) out += "arguments: " + type.arguments + "\n";
  std::string error;
  const std::unique_ptr<Block> b = default_instance(type, error);
  if (!b) return out + "its variables depend on its arguments (" + error + ")\n";
  out += "\nwith no arguments (syst " + type.name + "):\n\n";
  return out + tables_as_text(block_tables(*b));
}

std::string block_list() {
  std::vector<std::pair<std::string, std::string>> rows;
  for (const std::string& name : block_type_names()) rows.emplace_back(name, find_block_type(name)->summary);
  return two_columns(rows);  // aligned with the commands `help` lists above them
}

}  // namespace clyde::interp

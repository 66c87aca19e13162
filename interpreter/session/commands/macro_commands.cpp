// LET (macro variables) and WRITE (printing text and values).
#include <cctype>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/ops/const_eval.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

void CommandRunner::let() {
  const std::string_view rest = std::string_view(src_->text()).substr(cmd_.rest_offset, cmd_.end - cmd_.rest_offset);
  const size_t eq = rest.find('=');
  std::string name(eq == std::string_view::npos ? rest : rest.substr(0, eq));
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
  while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.erase(name.begin());
  if (!ast::is_identifier(name) || eq == std::string_view::npos)
    fail(cmd_.rest_offset, "expected LET name = expression");
  Diagnostics diags;
  auto expr = parse_expression(src_, cmd_.rest_offset + static_cast<uint32_t>(eq + 1), cmd_.end, diags);
  if (!expr) throw UserError{diags};
  s_.set_macro_variable(ast::lower(name), value_of(*expr));
}

void CommandRunner::write() {
  std::string line;
  for (size_t i = 0; i < cmd_.args.size(); ++i) {
    const ast::CommandArg& a = cmd_.args[i];
    std::string item;
    if (a.kind == ast::CommandArg::Kind::Quoted) {
      item = a.text;
    } else {
      // A word that is a number, an expression or a variable is shown as
      // its value; any other word as it is.
      Diagnostics quiet;
      auto expr = parse_expression(src_, a.offset, a.end, quiet);
      std::optional<double> v;
      if (expr)
        v = evaluate_constant(*expr, src_,
                              [&](const ast::Ref& r, Diagnostics& d) { return s_.name_value(r, src_, d); },
                              quiet);
      item = v ? format_number(*v, kShownDigits) : word(i);
    }
    line += (line.empty() ? "" : " ") + item;
  }
  s_.out() << line << '\n';
}

}  // namespace clyde::interp

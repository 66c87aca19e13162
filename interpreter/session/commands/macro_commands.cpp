// LET (macro variables) and WRITE (printing text and values).
#include <cctype>
#include "interpreter/session/command_runner.hpp"
#include "interpreter/ops/const_eval.hpp"
#include "lang/parse.hpp"

namespace clyde::interp {

namespace fs = std::filesystem;

void CommandRunner::let() {
  const auto& let = std::get<ast::Let>(cmd_.form);  // lang parsed `LET name = expression`
  s_.set_macro_variable(let.var.key, value_of(*let.value));
}

// Quoted text as it is; an expression as its value (an unknown name is an
// error, so a misspelt variable is not printed as a word); a macro formal
// whose text is no number (a file name) as that text; any other word as it
// is after `$` expansion.
void CommandRunner::write() {
  const auto& items = std::get<ast::Write>(cmd_.form).items;
  std::string line;
  for (size_t i = 0; i < items.size(); ++i) {
    const ast::WriteItem& item = items[i];
    std::string text;
    switch (item.kind) {
      case ast::WriteItem::Kind::Text:  // $NAME substituted, as in every quoted string
        text = i < cmd_.args.size() ? expand(i, item.text) : item.text;
        break;
      case ast::WriteItem::Kind::Word:
        text = i < cmd_.args.size() ? word(i) : item.text;
        break;
      case ast::WriteItem::Kind::Expression: {
        const auto* ref = std::get_if<ast::Ref>(&item.value->node);
        const std::string* formal = ref && !ref->system ? s_.macro_argument(ref->name.key) : nullptr;
        Diagnostics diags;
        const std::optional<double> v = evaluate_constant(
            *item.value, src_, [&](const ast::Ref& r, Diagnostics& d) { return s_.name_value(r, src_, d); },
            diags);
        if (v)
          text = format_number(*v, kShownDigits);
        else if (formal)
          text = *formal;
        else
          throw UserError{diags};
        break;
      }
    }
    line += (line.empty() ? "" : " ") + text;
  }
  s_.out() << line << '\n';
}

}  // namespace clyde::interp

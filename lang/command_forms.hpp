// Inside the parser: the commands with a syntax of their own (FOR, NEXT, IF,
// GOTO, LABEL, LET, WRITE), parsed once the command line is split into its
// verb and arguments. command_forms_grammar.cpp holds their grammar.
#pragma once

#include "lang/ast.hpp"
#include "lang/source.hpp"

namespace clyde::detail {

// Fills cmd.form from the text after the verb, [cmd.rest_offset, cmd.end),
// and from cmd.args (WRITE), when the verb has a form; leaves it empty for
// any other verb. Throws SyntaxError for a malformed form.
void parse_command_form(const Source& source, ast::Command& cmd);

}  // namespace clyde::detail

// Entry points of the parser: text in, syntax tree or diagnostics out.
// The grammar itself (Boost.Spirit X3) lives in the *_grammar.cpp files,
// each compiled once because X3 is expensive to instantiate.
#pragma once

#include <cstdint>

#include "lang/ast.hpp"
#include "lang/diagnostics.hpp"

namespace clyde {

// Parses every system of a file. On a syntax error the parser reports it and
// resumes at the next line, so one run reports all malformed lines. Systems
// that parsed completely are returned even when others had errors. A file of
// only blanks and comments is an error too.
ast::SystemFile parse_system_file(const SourcePtr& source, Diagnostics& diags);

// Parses command lines: one command per line, blank lines and `"` comments
// skipped. FOR, NEXT, IF, GOTO, LABEL, LET and WRITE get their form
// (ast::Command::form) too; a malformed one is reported, and its line left
// out, like any other malformed line. The forms of arguments that depend on
// macro arguments are parsed later (lang/argument_forms.hpp).
ast::CommandFile parse_command_file(const SourcePtr& source, Diagnostics& diags);

// Parses the whole of [begin, end) of `source` as one expression (for command
// arguments such as `simu 0 2*pi`). Returns nullptr after reporting an error.
ast::ExprPtr parse_expression(const SourcePtr& source, uint32_t begin,
                              uint32_t end, Diagnostics& diags);

// How a file begins, so that a command can tell a system file from a
// command file before parsing it. A misspelt system file's first word is near
// CONTINUOUS, DISCRETE or CONNECTING, or SYSTEM follows it; an empty one has
// only blanks and comments. parse_system_file reports both at their place.
enum class FileStart { System, MisspeltSystem, Empty, Other };
FileStart file_start(const Source& source);

// True when `source` looks like a system file (its first significant line
// starts with CONTINUOUS, DISCRETE or CONNECTING).
bool looks_like_system_file(const Source& source);

}  // namespace clyde

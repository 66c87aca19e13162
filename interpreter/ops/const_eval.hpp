// Evaluation of an expression that needs no model: values in system files
// (`tau: -pi/2`) and command arguments (`simu 0 2*pi`, `par k: kk`, where
// macro variables may appear).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "lang/ast.hpp"
#include "lang/diagnostics.hpp"

namespace clyde::interp {

// Resolves a name that is not a built-in constant; reports an error into the
// Diagnostics and returns nullopt when the name has no value.
using NameLookup =
    std::function<std::optional<double>(const ast::Ref& ref, Diagnostics& diags)>;

std::optional<double> evaluate_constant(const ast::Expr& expr,
                                        const SourcePtr& source,
                                        const NameLookup& lookup,
                                        Diagnostics& diags);

// Where `expr` stops being finite: its innermost part whose value is not
// finite although its operands are, as "ln(x-1) = nan for x-1 = -0.63".
// Empty when the whole is finite or a name already has a non-finite value
// (the place that computed it is the one to explain). `lookup` must not fail.
std::string non_finite_part(const ast::Expr& expr, const SourcePtr& source, const NameLookup& lookup);

// A lookup that accepts no names: "'x' is not a constant ..." with `hint`.
NameLookup constants_only(const SourcePtr& source, std::string hint);

}  // namespace clyde::interp

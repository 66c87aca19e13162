// Evaluation of an expression that needs no model: values in system files
// (`tau: -pi/2`) and command arguments (`simu 0 2*pi`, `par k: kk`, where
// macro variables may appear).
#pragma once

#include <functional>
#include <optional>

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

// A lookup that accepts no names: "'x' is not a constant ..." with `hint`.
NameLookup constants_only(const SourcePtr& source, std::string hint);

}  // namespace clyde::interp

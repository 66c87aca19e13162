// A system file's systems after name resolution: every variable of a system
// with its role, default and defining statement. Errors are collected for the
// whole file (undefined names, states without derivatives, double
// assignments, ...) before anything is run.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "interpreter/check/variable_role.hpp"
#include "interpreter/system/block.hpp"
#include "lang/ast.hpp"
#include "lang/diagnostics.hpp"

namespace clyde::interp {

struct Variable {
  std::string name;  // as first written
  std::string key;   // lower case
  VarKind kind = VarKind::Auxiliary;
  bool output = false;  // named in OUTPUT (or a block's output)
  uint32_t offset = 0;  // first mention
  int paired = -1;      // State <-> Derivative / DiscreteState <-> NextValue
  std::optional<double> value;  // default or initial value
  uint32_t value_offset = 0;
  const ast::Assignment* definition = nullptr;  // computed variables only

  bool is_state() const { return interp::is_state(kind); }
  bool computed() const { return is_computed(kind); }
};

struct CheckedSystem {
  std::shared_ptr<const ast::SystemFile> file;  // keeps the AST alive
  const ast::System* ast = nullptr;             // null for a native block
  std::shared_ptr<Block> block;                 // a native block, or null
  SourcePtr source;                             // a block's: "<block arm>", empty text
  std::string name, key;
  ast::SystemKind kind = ast::SystemKind::Continuous;

  std::vector<Variable> vars;
  std::unordered_map<std::string, int> index;  // key -> vars position
  std::vector<int> states;  // continuous or discrete, in declaration order
  int time_var = -1;
  int tsamp_var = -1;

  // Statements in source order. A connecting system's statements that assign
  // another system's input (u[sys] = ...) are in `connections`.
  std::vector<const ast::Assignment*> initial;
  std::vector<const ast::Assignment*> dynamic;
  std::vector<const ast::Assignment*> connections;
  // WHEN statements, in source order; each reset's target is a STATE of
  // this (continuous) system.
  std::vector<const ast::When*> whens;

  int find(std::string_view key) const;
  std::string kind_text() const;  // "CONTINUOUS SYSTEM proc"
};

using CheckedSystemPtr = std::shared_ptr<const CheckedSystem>;

// Checks every system of a parsed file; systems with errors are left out of
// the result and their errors added to `diags`.
std::vector<CheckedSystemPtr> check_systems(std::shared_ptr<const ast::SystemFile> file,
                                            Diagnostics& diags);

// A native block as a system named `name`: its variables become the
// system's, with the same roles as a parsed system's.
CheckedSystemPtr block_system(std::shared_ptr<Block> block, std::string name,
                              std::string type_name);

// Visits every name reference of an expression (for the checker and the
// model builder).
void for_each_ref(const ast::Expr& e, const std::function<void(const ast::Ref&)>& f);

}  // namespace clyde::interp

// What a variable is to its system: one role, and whether it is an output.
//
// Every variable has exactly one VarKind. Being an OUTPUT is the one fact
// orthogonal to it: states and computed variables may be outputs, inputs and
// the time variable may not. Whether a state is continuous or discrete is
// part of its role; the pairing of a state with its derivative or NEW value
// is Variable::paired. A native block's BlockVarKind maps onto these roles
// in block_system() (checked_system.cpp), so parsed systems and blocks look
// alike to everything after the checker.
#pragma once

#include <string_view>

namespace clyde::interp {

enum class VarKind {
  Input,          // set from outside (a connecting system), or its default
  Parameter,      // `name: value` for a name nothing assigns
  State,          // continuous state; its derivative is `paired`
  DiscreteState,  // discrete state; its NEW value is `paired`
  Time,           // the TIME variable
  // Computed: assigned by a statement of the system (or a block's unit).
  Derivative,     // named in DER: the derivative of state `paired`
  NextValue,      // named in NEW: the next value of discrete state `paired`
  SampleTime,     // named in TSAMP: the time of the next sample
  Auxiliary,      // any other assigned variable (OUTPUT y, y = ...)
};

constexpr bool is_state(VarKind k) { return k == VarKind::State || k == VarKind::DiscreteState; }

// Assigned by the system rather than set from outside or integrated.
constexpr bool is_computed(VarKind k) {
  return k == VarKind::Derivative || k == VarKind::NextValue || k == VarKind::SampleTime ||
         k == VarKind::Auxiliary;
}

// For messages: "input", "state", "computed variable", ...
std::string_view kind_name(VarKind k);

}  // namespace clyde::interp

#include "interpreter/check/variable_role.hpp"

namespace clyde::interp {

std::string_view kind_name(VarKind k) {
  switch (k) {
    case VarKind::Input: return "input";
    case VarKind::State: return "state";
    case VarKind::DiscreteState: return "discrete state";
    case VarKind::Parameter: return "parameter";
    case VarKind::Time: return "time variable";
    case VarKind::Derivative:
    case VarKind::NextValue:
    case VarKind::SampleTime:
    case VarKind::Auxiliary: return "computed variable";
  }
  return "variable";
}

}  // namespace clyde::interp

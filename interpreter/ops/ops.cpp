#include "interpreter/ops/ops.hpp"

namespace clyde::interp {

std::string_view op_name(Op op) {
  const auto i = static_cast<size_t>(op);
  return i <= op_count ? op_infos[i].name : "?";
}

}  // namespace clyde::interp

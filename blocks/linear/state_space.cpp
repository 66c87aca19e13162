#include "blocks/linear/state_space.hpp"

#include "blocks/linear/matrix_text.hpp"
#include "blocks/linear/state_space_block.hpp"

namespace clyde::blocks {

std::unique_ptr<interp::Block> make_ss(const std::vector<std::string>& args, std::string& error) {
  static const std::vector<std::string> names = {"A", "B", "C", "D"};
  std::vector<std::optional<Eigen::MatrixXd>> m(4);
  if (args.size() == 1) {
    auto read = read_matrix_file(args[0], names, error);
    if (!read) return nullptr;
    m = std::move(*read);
    for (size_t k = 0; k < 3; ++k)
      if (!m[k]) {
        error = args[0] + " gives no " + names[k] + " (it needs A, B and C; D is zero when left out)";
        return nullptr;
      }
  } else if (args.size() == 3 || args.size() == 4) {
    for (size_t k = 0; k < args.size(); ++k) {
      std::string why;
      m[k] = parse_matrix(args[k], why);
      if (!m[k]) {
        error = names[k] + ": " + why;
        return nullptr;
      }
    }
  } else {
    error = "ss takes a file of matrices, or A, B, C and optionally D, rows separated by ';': "
            "ss(0 1; -5 -2, 0; 1, 1 0)";
    return nullptr;
  }
  interp::StateSpace ss{*m[0], *m[1], *m[2],
                        m[3] ? *m[3] : Eigen::MatrixXd::Zero(m[2]->rows(), m[1]->cols())};
  error = state_space_problem(ss);
  if (!error.empty()) return nullptr;
  return std::make_unique<StateSpaceBlock>(std::move(ss));
}

}  // namespace clyde::blocks

#include "blocks/linear/transfer_function.hpp"

#include "blocks/linear/matrix_text.hpp"
#include "blocks/linear/state_space_block.hpp"

namespace clyde::blocks {

std::optional<interp::StateSpace> controllable_realisation(std::vector<double> num,
                                                           std::vector<double> den,
                                                           std::string& error) {
  // Leading zeros say nothing (`0 1` is 1).
  while (num.size() > 1 && num.front() == 0) num.erase(num.begin());
  while (den.size() > 1 && den.front() == 0) den.erase(den.begin());
  if (den.front() == 0) {
    error = "the denominator is zero";
    return std::nullopt;
  }
  if (num.size() > den.size()) {
    error = "G must be proper: the numerator's degree (" + std::to_string(num.size() - 1) +
            ") is above the denominator's (" + std::to_string(den.size() - 1) + ")";
    return std::nullopt;
  }
  const auto n = static_cast<Eigen::Index>(den.size() - 1);
  const double a0 = den.front();
  // Coefficients of s^n ... s^0, the numerator padded to the denominator's degree.
  std::vector<double> b(den.size() - num.size(), 0.0);
  b.insert(b.end(), num.begin(), num.end());
  for (double& c : b) c /= a0;
  for (double& c : den) c /= a0;
  interp::StateSpace ss{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1),
                        Eigen::MatrixXd::Zero(1, n), Eigen::MatrixXd::Constant(1, 1, b[0])};
  for (Eigen::Index k = 0; k + 1 < n; ++k) ss.A(k, k + 1) = 1;
  for (Eigen::Index k = 0; k < n; ++k) {
    // x_{k+1} multiplies s^k: its coefficients are a_{n-k} and b_{n-k}.
    const size_t power = static_cast<size_t>(n - k);
    ss.A(n - 1, k) = -den[power];
    ss.C(0, k) = b[power] - den[power] * b[0];
  }
  if (n > 0) ss.B(n - 1, 0) = 1;
  return ss;
}

std::unique_ptr<interp::Block> make_tf(const std::vector<std::string>& args, std::string& error) {
  if (args.size() != 2) {
    error = "tf takes the numerator's and the denominator's coefficients, highest power first: "
            "tf(1, 1 2 5) for 1/(s^2 + 2 s + 5)";
    return nullptr;
  }
  std::string why;
  const auto num = parse_numbers(args[0], why);
  if (!num) {
    error = "the numerator: " + why;
    return nullptr;
  }
  const auto den = parse_numbers(args[1], why);
  if (!den) {
    error = "the denominator: " + why;
    return nullptr;
  }
  auto ss = controllable_realisation(*num, *den, error);
  if (!ss) return nullptr;
  return std::make_unique<StateSpaceBlock>(std::move(*ss));
}

}  // namespace clyde::blocks

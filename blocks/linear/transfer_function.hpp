// The `tf` block: G(s) = (b0 s^m + ... + bm) / (a0 s^n + ... + an) from its
// coefficients, highest power first, proper (m <= n), realised in
// controllable canonical form: x1' = x2, ..., xn' = -(an x1 + ... + a1 xn)/a0
// + u, y = (bn - an b0') x1 + ... + (b1 - a1 b0') xn + b0' u, with the
// coefficients divided by a0 and b0' the s^n coefficient of the numerator.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interpreter/system/block.hpp"

namespace clyde::blocks {

// Nothing, with `error`, for a leading denominator coefficient of 0 or an
// improper G (numerator of higher degree).
std::optional<interp::StateSpace> controllable_realisation(std::vector<double> numerator,
                                                           std::vector<double> denominator,
                                                           std::string& error);

// `syst g=tf(NUM, DEN)`: NUM and DEN blank-separated coefficients,
// `tf(1, 1 2 5)` for 1 / (s^2 + 2 s + 5).
std::unique_ptr<interp::Block> make_tf(const std::vector<std::string>& args, std::string& error);

}  // namespace clyde::blocks

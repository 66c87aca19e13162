// Numbers and matrices as `tf` and `ss` take them: coefficients separated
// by blanks ("1 3 2"), matrix rows separated by `;` ("0 1; -5 -2"), and a
// file of named matrices.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace clyde::blocks {

// Blank-separated numbers; nothing, with `error`, for a word that is not
// one or for none at all.
std::optional<std::vector<double>> parse_numbers(const std::string& text, std::string& error);

// Rows separated by `;`, each blank-separated numbers, all of one length.
std::optional<Eigen::MatrixXd> parse_matrix(const std::string& text, std::string& error);

// A file of matrices, each introduced by its name at the start of a line
// (`A`, `B`, `C`, `D`, optionally followed by `:` or `=`), its rows on that
// line and the following ones (one a line, or separated by `;`); `"` and
// `#` begin comments. `names` lists the matrices that may appear; the
// result holds one entry per name (empty when absent). Errors name the file
// and line.
std::optional<std::vector<std::optional<Eigen::MatrixXd>>> read_matrix_file(
    const std::string& path, const std::vector<std::string>& names, std::string& error);

}  // namespace clyde::blocks

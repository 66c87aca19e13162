// Poles and zeros as the commands print them: sorted by magnitude, a
// complex-conjugate pair on one line as `re ± im j`.
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace clyde::interp {

// Smallest magnitude first; values of equal magnitude by real part, then a
// pair's positive imaginary part first, so that conjugates are neighbours.
void sort_by_magnitude(std::vector<std::complex<double>>& values);

// One line a real value or a conjugate pair ("-1 ± 2 j", "-3"), digits
// significant digits, for values sorted by sort_by_magnitude. A pair's two
// members are recognised as conjugates within a relative 1e-9 of each other,
// since computed eigenvalues of a real matrix come in exact pairs but
// roots found one by one may not.
std::vector<std::string> complex_lines(const std::vector<std::complex<double>>& sorted, int digits);

// The first `count` of sorted values, a pair kept whole (so possibly
// count + 1 values).
std::vector<std::complex<double>> first_values(const std::vector<std::complex<double>>& sorted,
                                               int count);

}  // namespace clyde::interp

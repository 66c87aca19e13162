// The dominant oscillation frequency of a sampled signal, two ways: from the
// times it crosses its mean, and from the peak of its spectrum.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace clyde::interp {

struct FrequencyEstimate {
  double crossings_omega = 0;  // rad/s, from mean crossings
  int crossings = 0;           // how many
  double spectrum_omega = 0;   // rad/s, the largest peak of the windowed spectrum
};

// t must increase. Returns nullopt with `why` when the signal does not
// oscillate (fewer than three mean crossings) or is too short.
std::optional<FrequencyEstimate> dominant_frequency(const std::vector<double>& t,
                                                    const std::vector<double>& y,
                                                    std::string& why);

}  // namespace clyde::interp

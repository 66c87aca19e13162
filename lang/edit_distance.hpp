// How far apart two words are, for "did you mean ...?": the Levenshtein
// distance, letters compared case-insensitively. One function for lang's
// keyword suggestions and the interpreter's name suggestions, so both judge
// a misspelling alike.
#pragma once

#include <cstddef>
#include <string_view>

namespace clyde {

size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace clyde

#pragma once
// "Did you mean ...?" for a misspelt key: the known key nearest to what was
// written, by Damerau-Levenshtein distance (a swap of two neighbours, as in
// "amplitdue", counts as one edit), when it is near enough to be a typo.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pheagle {

// Edits (insert, delete, substitute, swap neighbours) from a to b.
int edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word` within max(1, |word| / 3) edits (a third
// of the word: "rate" for "rat", not "dt_s" for "kp"); ties go to the first.
std::optional<std::string> nearest_key(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace pheagle

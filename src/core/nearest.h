// The nearest of a list of names to a misspelt one (case-insensitive edit distance), for
// "did you mean ...?" hints in the description's and the command line's messages.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fcd {

// Levenshtein distance between |a| and |b| ignoring ASCII case.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate nearest to |name| when it is near enough to be a plausible slip: a distance
// of at most a third of the longer name (at least 1, and 2 for names of 4 or more letters),
// or one name a prefix of the other (case-insensitive). Ties keep the first candidate.
std::optional<std::string> nearestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace fcd

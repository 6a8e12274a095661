#pragma once
// "Did you mean ...?": the declared names nearest to a misspelt one, by edit distance.
#include <string>
#include <string_view>
#include <vector>

namespace vesicle {

/// Optimal-string-alignment edit distance between `a` and `b`: the fewest insertions,
/// deletions, substitutions and swaps of two adjacent characters turning one into the other
/// (Levenshtein plus adjacent transpositions, so "t_ned" is one edit from "t_end").
/// Case-sensitive, byte-wise.
int edit_distance(std::string_view a, std::string_view b);

/// The candidates at the smallest edit distance from `name`, in their given order, provided
/// that distance is close enough to be a plausible misspelling: at most 1 + |name| / 4 and
/// smaller than |name| (so a one-letter typo of a one-letter name suggests nothing).
/// Empty if no candidate is close enough; exact matches (distance 0) are never suggested.
std::vector<std::string> nearest_names(std::string_view name,
                                       const std::vector<std::string>& candidates);

/// " (did you mean 'eps'?)" or " (did you mean 'k1' or 'k2'?)" from nearest_names, with
/// `quote` around each name ('\'' for keys, '"' for string values); empty if nothing is close.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates,
                         char quote = '\'');

}  // namespace vesicle

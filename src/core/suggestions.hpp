#pragma once
// "Did you mean" hints for typos in keys, kinds and value names.
#include <string>
#include <vector>

namespace cgem {

// Edit distance counting a swap of neighbours as one edit (fsp -> fps).
std::size_t editDistance(const std::string& a, const std::string& b);

// The allowed name nearest to a typo, if it is near enough to be meant; else "".
std::string closestName(const std::string& typo, const std::vector<std::string>& allowed);

// " (did you mean 'x'?)" or "".
std::string didYouMean(const std::string& typo, const std::vector<std::string>& allowed);

}  // namespace cgem

#pragma once
// "Did you mean ...": the nearest of a set of valid names, by edit distance.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace softgrain::core {

std::size_t editDistance(std::string_view a, std::string_view b);

// The closest candidate, if it is close enough to be a plausible typo.
std::optional<std::string> nearestName(std::string_view name, std::span<const std::string> candidates);

// "a, b, c" in sorted order.
std::string joinSorted(std::vector<std::string> names);

// The names of a selection table's entries (any range of rows with a `name` member), in its order.
std::vector<std::string> namesOf(const auto& table)
{
    std::vector<std::string> names;
    for (const auto& entry : table) names.emplace_back(entry.name);
    return names;
}

} // namespace softgrain::core

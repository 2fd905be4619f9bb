#include "dem/ModelCoefficients.hpp"

#include <stdexcept>

namespace softgrain::dem {

double ModelCoefficients::get(std::string_view key) const
{
    if (const auto it = values_.find(key); it != values_.end())
        return it->second;
    std::string present;
    for (const auto& [name, value] : values_)
        present += (present.empty() ? "" : ", ") + name;
    throw std::invalid_argument("contact coefficient '" + std::string(key) + "' is required but missing (given: " +
                                (present.empty() ? std::string("none") : present) + ")");
}

double ModelCoefficients::getOrDefault(std::string_view key, double fallback) const
{
    const auto it = values_.find(key);
    return it != values_.end() ? it->second : fallback;
}

} // namespace softgrain::dem

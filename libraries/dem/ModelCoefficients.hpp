#pragma once
// The coefficients of a contact model as plain key-value pairs. Applications fill it from the
// sub-dictionary named after the model (constant/contactProperties); the library never parses
// files itself. A missing key fails with the keys that are present.
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>

namespace softgrain::dem {

class ModelCoefficients {
public:
    ModelCoefficients() = default;
    ModelCoefficients(std::initializer_list<std::pair<const std::string, double>> values) : values_(values) {}

    void set(const std::string& key, double value) { values_[key] = value; }
    [[nodiscard]] bool found(std::string_view key) const { return values_.find(key) != values_.end(); }
    // Throws std::invalid_argument naming the key and the keys that exist.
    [[nodiscard]] double get(std::string_view key) const;
    [[nodiscard]] double getOrDefault(std::string_view key, double fallback) const;

private:
    std::map<std::string, double, std::less<>> values_;
};

} // namespace softgrain::dem

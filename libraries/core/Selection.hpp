#pragma once
// Run-time selection by name: the one way a dictionary chooses a model (contact sub-models,
// membrane materials, element formulations, actuation modes, ramp laws, settling modes). A table
// is any range of rows with a `name` member, defined beside the models it lists; each row carries
// what its model needs (a factory, the coefficients it reads, an enum). No macros, no static
// registration, no global state.
//
//   const auto& law = core::selectByName(dict, "law", "ramp law", core::rampLaws(), out, "linear");
//   // prints "Selecting ramp law linear"; an unknown name is an InputError at the keyword's file
//   // and line, with "did you mean ..." and the valid names sorted (Dictionary::getChoice)
#include <algorithm>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Messages.hpp"
#include "core/Suggest.hpp"

namespace softgrain::core {

// Reads the name at keyword (fallback when the keyword is absent, if one is given), prints
// "Selecting <role> <name>" and returns the table's row. The other rows' names may stay unread:
// their coefficient sub-dictionaries are kept for a switch back.
template <class Table>
const auto& selectByName(const Dictionary& dict, std::string_view keyword, std::string_view role, const Table& table,
                         const Messages& out, const std::optional<std::string>& fallback = std::nullopt)
{
    const std::vector<std::string> names = namesOf(table);
    const std::string name = fallback ? dict.getChoiceOrDefault(keyword, names, *fallback) : dict.getChoice(keyword, names);
    for (const auto& other : names)
        if (other != name) dict.allowUnread(other);
    out.info("Selecting %.*s %s\n", static_cast<int>(role.size()), role.data(), name.c_str());
    return *std::find_if(std::begin(table), std::end(table), [&](const auto& row) { return row.name == name; });
}

} // namespace softgrain::core

#pragma once
// Run-time selection of a model by name: a plain table of (name, factory) rows, built where it is
// used. No macros, no static registration: the table is a value the caller owns.
//
//   const ModelTable<NormalModel, const Dictionary&> normalModels{"normal contact model", {
//       {"hertz", [](const Dictionary& d) { return std::make_unique<HertzNormal>(d); }},
//   }};
//   auto model = normalModels.select(dict, "normalModel");   // prints "Selecting normal contact model hertz"
#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"
#include "core/Suggest.hpp"

namespace softgrain::core {

template <class Model, class... Args>
class ModelTable {
public:
    using Factory = std::function<std::unique_ptr<Model>(Args...)>;
    struct Row {
        std::string name;
        Factory make;
    };

    ModelTable(std::string role, std::vector<Row> rows) : role_(std::move(role)), rows_(std::move(rows)) {}

    const std::string& role() const { return role_; }

    std::vector<std::string> names() const
    {
        std::vector<std::string> names;
        for (const auto& row : rows_) names.push_back(row.name);
        std::sort(names.begin(), names.end());
        return names;
    }

    bool contains(const std::string& name) const { return find(name) != nullptr; }

    // Reads the model name from dict's keyword, checks it, prints "Selecting <role> <name>" and
    // builds the model. Coefficient sub-dictionaries of the other models may stay unread.
    std::unique_ptr<Model> select(const Dictionary& dict, std::string_view keyword, Args... args) const
    {
        const std::string name = selectName(dict, keyword);
        return find(name)->make(std::forward<Args>(args)...);
    }

    // The same with a default name when the keyword is absent.
    std::string selectName(const Dictionary& dict, std::string_view keyword, const std::string& fallback = {}) const
    {
        const bool given = dict.found(keyword);
        if (!given && fallback.empty()) dict.entry(keyword);   // throws: missing keyword
        const std::string name = given ? dict.get<std::string>(keyword) : fallback;
        if (!find(name)) {
            std::string message = "unknown " + role_ + " '" + name + "'";
            const auto valid = names();
            if (const auto near = nearestName(name, valid)) message += "; did you mean '" + *near + "'?";
            else message += '.';
            message += " Valid " + role_ + "s: " + joinSorted(valid);
            throw dict.error(keyword, message);
        }
        for (const auto& row : rows_)
            if (row.name != name) dict.allowUnread(row.name);
        std::cout << "Selecting " << role_ << ' ' << name << (given ? "" : " (default)") << '\n';
        return name;
    }

    std::unique_ptr<Model> create(const std::string& name, Args... args) const
    {
        const Row* row = find(name);
        if (!row) throw InputError({}, "", "unknown " + role_ + " '" + name + "'. Valid " + role_ + "s: " + joinSorted(names()));
        return row->make(std::forward<Args>(args)...);
    }

private:
    const Row* find(const std::string& name) const
    {
        for (const auto& row : rows_)
            if (row.name == name) return &row;
        return nullptr;
    }

    std::string role_;
    std::vector<Row> rows_;
};

} // namespace softgrain::core

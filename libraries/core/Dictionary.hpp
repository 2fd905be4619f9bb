#pragma once
// Dictionaries in OpenFOAM's syntax: a FoamFile header, `keyword value;` entries, sub-dictionaries
// in braces, lists in parentheses, // and /* */ comments and #include "file".
//
// Look-ups are typed and remember which keywords the code asked for. checkAllRead() then fails on
// any entry that no code read, suggesting the nearest keyword that was asked for: a misspelt
// keyword is an error, never a silent fall-back to a default.
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/InputError.hpp"
#include "core/Token.hpp"

namespace softgrain::core {

class Dictionary;

struct Entry {
    std::string keyword;
    SourceLocation where;
    std::vector<Token> value;          // tokens of a primitive or list entry
    std::vector<Dictionary> subDict;   // exactly one element for a sub-dictionary entry
    bool isDict() const { return !subDict.empty(); }
};

class Dictionary {
public:
    Dictionary() = default;
    explicit Dictionary(std::string scope) : scope_(std::move(scope)) {}

    // Reads and parses a file; throws InputError naming file:line for any syntax error.
    static Dictionary readFile(const std::filesystem::path& file);
    static Dictionary parse(std::string_view text, const std::string& fileName);

    const std::string& scope() const { return scope_; }
    const SourceLocation& where() const { return where_; }

    bool found(std::string_view keyword) const;
    bool isDict(std::string_view keyword) const;
    const Entry& entry(std::string_view keyword) const;   // throws when missing
    const Dictionary& subDict(std::string_view keyword) const;
    std::vector<std::string> keywords() const;

    template <class T> T get(std::string_view keyword) const;
    template <class T> T getOrDefault(std::string_view keyword, const T& fallback) const
    {
        return found(keyword) ? get<T>(keyword) : fallback;
    }
    // Numbers with a physical meaning: sizes, moduli, densities must be positive.
    double getPositive(std::string_view keyword) const;
    double getPositiveOrDefault(std::string_view keyword, double fallback) const;
    double getInRange(std::string_view keyword, double low, double high, bool lowOpen = false, bool highOpen = false) const;
    // A word that must be one of the given choices; the error lists them sorted.
    std::string getChoice(std::string_view keyword, std::span<const std::string> choices) const;
    std::string getChoiceOrDefault(std::string_view keyword, std::span<const std::string> choices, const std::string& fallback) const;

    // An error located at an entry (or at the dictionary when the entry is missing).
    InputError error(std::string_view keyword, const std::string& message) const;

    // Keywords that are allowed to be present without being read (e.g. the coefficient
    // dictionaries of models that were not selected).
    void allowUnread(std::string_view keyword) const;
    // Throws for the first entry, at any depth, that no look-up asked for.
    void checkAllRead() const;

    // Writing (for case set-up and sweep tools): values are given as dictionary text.
    void set(std::string_view keyword, std::string_view valueText);
    Dictionary& setSubDict(std::string_view keyword);
    bool remove(std::string_view keyword);
    // Path look-up "a/b/c" through sub-dictionaries.
    Dictionary* findScope(std::string_view slashPath);
    std::string toString(int indent = 0) const;
    // Writes with a FoamFile header, atomically (temporary file, then rename).
    void writeFile(const std::filesystem::path& file, std::string_view object) const;

private:
    friend class DictionaryParser;
    const Entry* findEntry(std::string_view keyword) const;
    void markRead(std::string_view keyword) const;
    std::string describeTokens(const std::vector<Token>& tokens) const;

    std::string scope_;
    SourceLocation where_;
    std::vector<Entry> entries_;
    mutable std::set<std::string, std::less<>> queried_;
    mutable std::set<std::string, std::less<>> read_;
    mutable std::set<std::string, std::less<>> allowed_;
};

template <> double Dictionary::get<double>(std::string_view) const;
template <> int Dictionary::get<int>(std::string_view) const;
template <> bool Dictionary::get<bool>(std::string_view) const;
template <> std::string Dictionary::get<std::string>(std::string_view) const;
template <> Eigen::Vector3d Dictionary::get<Eigen::Vector3d>(std::string_view) const;
template <> std::vector<double> Dictionary::get<std::vector<double>>(std::string_view) const;
template <> std::vector<int> Dictionary::get<std::vector<int>>(std::string_view) const;
template <> std::vector<std::string> Dictionary::get<std::vector<std::string>>(std::string_view) const;

} // namespace softgrain::core

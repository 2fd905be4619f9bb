#include "core/Dictionary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/AtomicFile.hpp"
#include "core/FileText.hpp"
#include "core/Suggest.hpp"

namespace softgrain::core {

// ---------------------------------------------------------------------------------------------
// Parsing
// ---------------------------------------------------------------------------------------------

class DictionaryParser {
public:
    void parseFile(Dictionary& into, const std::filesystem::path& file, const SourceLocation& includedFrom)
    {
        std::error_code ec;
        const auto canonical = std::filesystem::weakly_canonical(file, ec);
        if (std::find(openFiles_.begin(), openFiles_.end(), canonical) != openFiles_.end())
            throw InputError(includedFrom, "#include", "include loop: '" + file.string() + "' is already being read");
        const std::optional<std::string> text = readFileText(file);
        if (!text) {
            if (includedFrom.file.empty()) throw InputError({file.string(), 0}, "", "cannot open dictionary file");
            throw InputError(includedFrom, "#include", "cannot open included file '" + file.string() + "'");
        }
        openFiles_.push_back(canonical);
        parseText(into, *text, file.string());
        openFiles_.pop_back();
    }

    void parseText(Dictionary& into, std::string_view text, const std::string& fileName)
    {
        const std::vector<Token> tokens = tokenize(text, fileName);
        std::size_t position = 0;
        parseEntries(into, tokens, position, fileName, nullptr);
    }

private:
    void parseEntries(Dictionary& dict, const std::vector<Token>& tokens, std::size_t& at, const std::string& file,
                      const Token* openBrace)
    {
        while (true) {
            if (at >= tokens.size()) {
                if (openBrace)
                    throw InputError({file, openBrace->line}, "", "unterminated sub-dictionary: '{' has no closing '}'");
                return;
            }
            const Token& t = tokens[at++];
            const SourceLocation where{file, t.line};
            if (t.kind == Token::Kind::Punct && t.text == "}") {
                if (openBrace) return;
                throw InputError(where, "", "unexpected '}' with no matching '{'");
            }
            if (t.kind == Token::Kind::Directive) {
                if (t.text != "#include") throw InputError(where, t.text, "unknown directive; valid directives: #include");
                if (at >= tokens.size() || tokens[at].kind != Token::Kind::String)
                    throw InputError(where, "#include", "expected a quoted file name after #include");
                const std::filesystem::path target = std::filesystem::path(file).parent_path() / tokens[at++].text;
                parseFile(dict, target, where);
                continue;
            }
            if (t.kind != Token::Kind::Word && t.kind != Token::Kind::String)
                throw InputError(where, "", "expected a keyword, found '" + t.text + "'");

            Entry entry;
            entry.keyword = t.text;
            entry.where = where;
            if (at < tokens.size() && tokens[at].kind == Token::Kind::Punct && tokens[at].text == "{") {
                const Token& brace = tokens[at++];
                Dictionary sub(dict.scope_.empty() ? t.text : dict.scope_ + "/" + t.text);
                sub.where_ = {file, brace.line};
                parseEntries(sub, tokens, at, file, &brace);
                entry.subDict.push_back(std::move(sub));
            } else {
                readValue(entry, tokens, at, file);
            }
            insert(dict, std::move(entry));
        }
    }

    // A value runs to the ';' at list depth 0. Outside a list it must stay on one line: a value
    // that runs on to the next line is almost always a forgotten ';'.
    static void readValue(Entry& entry, const std::vector<Token>& tokens, std::size_t& at, const std::string& file)
    {
        int depth = 0;
        int lastLine = entry.where.line;
        const auto missingSemicolon = [&] {
            return InputError({file, lastLine}, entry.keyword, "missing ';' at the end of the entry");
        };
        while (true) {
            if (at >= tokens.size()) throw missingSemicolon();
            const Token& t = tokens[at];
            if (t.kind == Token::Kind::Punct) {
                if (t.text == ";" && depth == 0) { ++at; break; }
                if (t.text == "{" || t.text == "}") {
                    if (depth == 0) throw missingSemicolon();
                    throw InputError({file, t.line}, entry.keyword, "unexpected '" + t.text + "' inside a list");
                }
                if (t.text == "(") ++depth;
                if (t.text == ")") {
                    if (depth == 0) throw InputError({file, t.line}, entry.keyword, "unbalanced ')'");
                    --depth;
                }
            }
            if (depth == 0 && t.line > lastLine && !(t.kind == Token::Kind::Punct && t.text == ")")) throw missingSemicolon();
            if (depth > 0 && t.kind == Token::Kind::Punct && t.text == ";")
                throw InputError({file, t.line}, entry.keyword, "';' inside a list: a ')' is missing");
            lastLine = t.line;
            entry.value.push_back(t);
            ++at;
        }
        if (entry.value.empty()) throw InputError(entry.where, entry.keyword, "has no value before ';'");
    }

    // A later entry with the same keyword replaces the earlier one (as in OpenFOAM), which is
    // how an #include'd default is overridden.
    static void insert(Dictionary& dict, Entry entry)
    {
        for (auto& existing : dict.entries_)
            if (existing.keyword == entry.keyword) { existing = std::move(entry); return; }
        dict.entries_.push_back(std::move(entry));
    }

    std::vector<std::filesystem::path> openFiles_;
};

Dictionary Dictionary::readFile(const std::filesystem::path& file)
{
    Dictionary dict;
    dict.where_ = {file.string(), 0};
    DictionaryParser().parseFile(dict, file, {});
    dict.allowUnread("FoamFile");
    return dict;
}

Dictionary Dictionary::parse(std::string_view text, const std::string& fileName)
{
    Dictionary dict;
    dict.where_ = {fileName, 0};
    DictionaryParser().parseText(dict, text, fileName);
    dict.allowUnread("FoamFile");
    return dict;
}

// ---------------------------------------------------------------------------------------------
// Look-up
// ---------------------------------------------------------------------------------------------

const Entry* Dictionary::findEntry(std::string_view keyword) const
{
    for (const auto& e : entries_)
        if (e.keyword == keyword) return &e;
    return nullptr;
}

void Dictionary::markRead(std::string_view keyword) const
{
    queried_.emplace(keyword);
    read_.emplace(keyword);
}

bool Dictionary::found(std::string_view keyword) const
{
    queried_.emplace(keyword);
    return findEntry(keyword) != nullptr;
}

bool Dictionary::isDict(std::string_view keyword) const
{
    const Entry* e = findEntry(keyword);
    return e && e->isDict();
}

std::vector<std::string> Dictionary::keywords() const
{
    std::vector<std::string> names;
    for (const auto& e : entries_) names.push_back(e.keyword);
    return names;
}

InputError Dictionary::error(std::string_view keyword, const std::string& message) const
{
    const Entry* e = findEntry(keyword);
    return InputError(e ? e->where : where_, std::string(keyword), message);
}

const Entry& Dictionary::entry(std::string_view keyword) const
{
    queried_.emplace(keyword);
    const Entry* e = findEntry(keyword);
    if (!e) {
        std::string message = "missing in " + (scope_.empty() ? std::string("the top level") : "'" + scope_ + "'");
        std::vector<std::string> unread;
        for (const auto& other : entries_)
            if (!read_.count(other.keyword)) unread.push_back(other.keyword);
        if (const auto near = nearestName(keyword, unread)) {
            const Entry* typo = findEntry(*near);
            message += "; found '" + *near + "' at " + typo->where.str() + " instead: a typo?";
        }
        throw InputError(where_, std::string(keyword), message);
    }
    markRead(keyword);
    return *e;
}

const Dictionary& Dictionary::subDict(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    if (!e.isDict())
        throw InputError(e.where, e.keyword, "expected a sub-dictionary { ... }, found '" + describeTokens(e.value) + "'");
    return e.subDict.front();
}

std::string Dictionary::describeTokens(const std::vector<Token>& tokens) const
{
    std::string text;
    for (const auto& t : tokens) {
        if (!text.empty() && text.back() != '(' && t.text != ")") text += ' ';
        text += t.kind == Token::Kind::String ? "\"" + t.text + "\"" : t.text;
    }
    return text;
}

namespace {

std::optional<double> toNumber(const Token& t)
{
    if (t.kind != Token::Kind::Number) return std::nullopt;
    double value = 0;
    std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
    return value;
}

// The tokens between '(' and ')' of a list entry, or nullopt when it is not a flat list.
std::optional<std::vector<Token>> listItems(const std::vector<Token>& value)
{
    std::size_t first = 0;
    // OpenFOAM allows a length prefix: 3(1 2 3).
    if (value.size() >= 2 && value[0].kind == Token::Kind::Number && value[1].text == "(") first = 1;
    if (value.size() < first + 2 || value[first].text != "(" || value.back().text != ")") return std::nullopt;
    std::vector<Token> items(value.begin() + first + 1, value.end() - 1);
    for (const auto& t : items)
        if (t.kind == Token::Kind::Punct) return std::nullopt;
    return items;
}

} // namespace

template <> double Dictionary::get<double>(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    if (e.isDict()) throw InputError(e.where, e.keyword, "expected a number, found a sub-dictionary");
    if (e.value.size() != 1 || !toNumber(e.value[0]))
        throw InputError(e.where, e.keyword, "expected a number, found '" + describeTokens(e.value) + "'");
    const double value = *toNumber(e.value[0]);
    if (!std::isfinite(value)) throw InputError(e.where, e.keyword, "expected a finite number, found '" + e.value[0].text + "'");
    return value;
}

template <> int Dictionary::get<int>(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    int value = 0;
    const bool ok = !e.isDict() && e.value.size() == 1 && e.value[0].kind == Token::Kind::Number
        && std::from_chars(e.value[0].text.data(), e.value[0].text.data() + e.value[0].text.size(), value).ptr
               == e.value[0].text.data() + e.value[0].text.size();
    if (!ok) throw InputError(e.where, e.keyword, "expected an integer, found '" + describeTokens(e.value) + "'");
    return value;
}

template <> bool Dictionary::get<bool>(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    if (!e.isDict() && e.value.size() == 1) {
        const std::string& w = e.value[0].text;
        if (w == "true" || w == "yes" || w == "on") return true;
        if (w == "false" || w == "no" || w == "off") return false;
    }
    throw InputError(e.where, e.keyword, "expected a switch (true/false, yes/no, on/off), found '" + describeTokens(e.value) + "'");
}

template <> std::string Dictionary::get<std::string>(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    if (e.isDict() || e.value.size() != 1 || e.value[0].kind == Token::Kind::Punct)
        throw InputError(e.where, e.keyword, "expected a single word, found '" + (e.isDict() ? std::string("{ ... }") : describeTokens(e.value)) + "'");
    return e.value[0].text;
}

template <> std::vector<double> Dictionary::get<std::vector<double>>(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    const auto items = e.isDict() ? std::nullopt : listItems(e.value);
    if (!items) throw InputError(e.where, e.keyword, "expected a list of numbers ( ... ), found '" + describeTokens(e.value) + "'");
    std::vector<double> values;
    for (const auto& t : *items) {
        const auto v = toNumber(t);
        if (!v) throw InputError(e.where, e.keyword, "expected a list of numbers, found '" + t.text + "' in it");
        values.push_back(*v);
    }
    return values;
}

template <> std::vector<int> Dictionary::get<std::vector<int>>(std::string_view keyword) const
{
    const std::vector<double> values = get<std::vector<double>>(keyword);
    std::vector<int> ints;
    for (double v : values) {
        if (v != std::floor(v)) throw error(keyword, "expected a list of integers, found " + std::to_string(v) + " in it");
        ints.push_back(static_cast<int>(v));
    }
    return ints;
}

template <> std::vector<std::string> Dictionary::get<std::vector<std::string>>(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    const auto items = e.isDict() ? std::nullopt : listItems(e.value);
    if (!items) throw InputError(e.where, e.keyword, "expected a list of words ( ... ), found '" + describeTokens(e.value) + "'");
    std::vector<std::string> words;
    for (const auto& t : *items) words.push_back(t.text);
    return words;
}

template <> Eigen::Vector3d Dictionary::get<Eigen::Vector3d>(std::string_view keyword) const
{
    const Entry& e = entry(keyword);
    const auto items = e.isDict() ? std::nullopt : listItems(e.value);
    if (!items || items->size() != 3 || !toNumber((*items)[0]) || !toNumber((*items)[1]) || !toNumber((*items)[2]))
        throw InputError(e.where, e.keyword, "expected a vector (x y z), found '" + describeTokens(e.value) + "'");
    return {*toNumber((*items)[0]), *toNumber((*items)[1]), *toNumber((*items)[2])};
}

double Dictionary::getPositive(std::string_view keyword) const
{
    const double value = get<double>(keyword);
    if (!(value > 0.0)) throw error(keyword, "expected a positive number, found " + describeTokens(entry(keyword).value));
    return value;
}

double Dictionary::getPositiveOrDefault(std::string_view keyword, double fallback) const
{
    return found(keyword) ? getPositive(keyword) : fallback;
}

double Dictionary::getInRange(std::string_view keyword, double low, double high, bool lowOpen, bool highOpen) const
{
    const double value = get<double>(keyword);
    const bool aboveLow = lowOpen ? value > low : value >= low;
    const bool belowHigh = highOpen ? value < high : value <= high;
    if (!aboveLow || !belowHigh) {
        std::ostringstream range;
        range << (lowOpen ? "(" : "[") << low << ", " << high << (highOpen ? ")" : "]");
        throw error(keyword, "expected a number in " + range.str() + ", found " + describeTokens(entry(keyword).value));
    }
    return value;
}

std::string Dictionary::getChoice(std::string_view keyword, std::span<const std::string> choices) const
{
    const std::string value = get<std::string>(keyword);
    if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
        std::string message = "unknown choice '" + value + "'";
        if (const auto near = nearestName(value, choices)) message += "; did you mean '" + *near + "'?";
        else message += '.';
        message += " Valid choices: " + joinSorted({choices.begin(), choices.end()});
        throw error(keyword, message);
    }
    return value;
}

std::string Dictionary::getChoiceOrDefault(std::string_view keyword, std::span<const std::string> choices,
                                           const std::string& fallback) const
{
    return found(keyword) ? getChoice(keyword, choices) : fallback;
}

void Dictionary::allowUnread(std::string_view keyword) const
{
    allowed_.emplace(keyword);
}

void Dictionary::checkAllRead() const
{
    for (const auto& e : entries_) {
        if (!read_.count(e.keyword) && !allowed_.count(e.keyword)) {
            const std::vector<std::string> known(queried_.begin(), queried_.end());
            std::string message = "unknown keyword in " + (scope_.empty() ? std::string("the top level") : "'" + scope_ + "'");
            if (const auto near = nearestName(e.keyword, known)) message += "; did you mean '" + *near + "'?";
            message += known.empty() ? " No keyword is read here." : " Valid keywords here: " + joinSorted(known);
            throw InputError(e.where, e.keyword, message);
        }
        if (e.isDict() && read_.count(e.keyword)) e.subDict.front().checkAllRead();
    }
}

// ---------------------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------------------

void Dictionary::set(std::string_view keyword, std::string_view valueText)
{
    Entry entry;
    entry.keyword = std::string(keyword);
    entry.value = tokenize(valueText, "<set " + entry.keyword + ">");
    if (entry.value.empty()) throw InputError({}, entry.keyword, "cannot set an empty value");
    for (auto& existing : entries_)
        if (existing.keyword == keyword) {
            entry.where = existing.where;
            existing = std::move(entry);
            return;
        }
    entries_.push_back(std::move(entry));
}

Dictionary& Dictionary::setSubDict(std::string_view keyword)
{
    for (auto& existing : entries_)
        if (existing.keyword == keyword) {
            if (!existing.isDict()) {
                existing.value.clear();
                existing.subDict.emplace_back(scope_.empty() ? existing.keyword : scope_ + "/" + existing.keyword);
            }
            return existing.subDict.front();
        }
    Entry entry;
    entry.keyword = std::string(keyword);
    entry.subDict.emplace_back(scope_.empty() ? entry.keyword : scope_ + "/" + entry.keyword);
    entries_.push_back(std::move(entry));
    return entries_.back().subDict.front();
}

bool Dictionary::remove(std::string_view keyword)
{
    const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.keyword == keyword; });
    if (it == entries_.end()) return false;
    entries_.erase(it);
    return true;
}

Dictionary* Dictionary::findScope(std::string_view slashPath)
{
    Dictionary* scope = this;
    while (!slashPath.empty()) {
        const auto slash = slashPath.find('/');
        const std::string_view head = slashPath.substr(0, slash);
        Entry* next = nullptr;
        for (auto& e : scope->entries_)
            if (e.keyword == head && e.isDict()) next = &e;
        if (!next) return nullptr;
        scope = &next->subDict.front();
        slashPath = slash == std::string_view::npos ? std::string_view{} : slashPath.substr(slash + 1);
    }
    return scope;
}

std::string Dictionary::toString(int indent) const
{
    const std::string pad(4 * indent, ' ');
    std::string text;
    for (const auto& e : entries_) {
        if (e.isDict()) {
            text += pad + e.keyword + "\n" + pad + "{\n" + e.subDict.front().toString(indent + 1) + pad + "}\n";
        } else {
            std::string key = e.keyword;
            if (key.size() < 15) key.resize(16, ' ');
            else key += ' ';
            text += pad + key + describeTokens(e.value) + ";\n";
        }
    }
    return text;
}

void Dictionary::writeFile(const std::filesystem::path& file, std::string_view object) const
{
    std::string text = "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n    object      " + std::string(object) + ";\n}\n\n";
    Dictionary body = *this;
    body.remove("FoamFile");
    text += body.toString();
    writeFileAtomically(file, text);
}

} // namespace softgrain::core

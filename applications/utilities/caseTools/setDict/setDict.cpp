// setDict: reads or sets one entry of a case dictionary, through the dictionary writer.
//
// Description
//     Scripts (tutorials' Allrun in test mode, parameter sweeps) change dictionaries with this
//     rather than with sed: the file is parsed, the entry replaced (or added), and the file
//     written back atomically. An existing one-line entry of the file itself has its value
//     replaced in the file's own text, so that comments and layout stay; the result must parse
//     to the dictionary with the entry set, else (and for a new entry, a list over several lines,
//     a file with an #include, -remove) the file is written in canonical form, without comments
//     and with the included entries written into it. Sub-dictionary entries are addressed by a path, e.g. quasiStatic/membraneDamping.
//     Without -set it prints the entry's value; -remove deletes the entry.
//
// Usage
//     setDict [-case DIR] -dict system/controlDict -entry quasiStatic/membraneDamping [-set VALUE | -remove]
#include <iostream>
#include <optional>
#include <regex>

#include "core/Application.hpp"
#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/FileText.hpp"

using namespace softgrain;

namespace {

// The file's text with keyword's value on line `line` (1-based) replaced by value, if that line
// holds `keyword <value>;` before any comment.
std::optional<std::string> withValueReplaced(const std::string& text, int line, const std::string& keyword, const std::string& value)
{
    std::size_t begin = 0;
    for (int l = 1; l < line; ++l) {
        begin = text.find('\n', begin);
        if (begin == std::string::npos) return std::nullopt;
        ++begin;
    }
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    std::string code = text.substr(begin, end - begin);
    if (const auto comment = code.find("//"); comment != std::string::npos) code.resize(comment);
    const std::regex entry("(^|[\\s{;])" + std::regex_replace(keyword, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                           R"((\s+)([^;{}]*[^;{}\s])\s*;)");
    std::smatch match;
    if (!std::regex_search(code, match, entry)) return std::nullopt;
    const std::size_t valueStart = begin + static_cast<std::size_t>(match.position(3));
    return text.substr(0, valueStart) + value + text.substr(valueStart + static_cast<std::size_t>(match.length(3)));
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"setDict", "Reads or sets one entry of a case dictionary (sub-dictionary paths with '/').",
                             {{"dict", "FILE", "dictionary, relative to the case (e.g. system/controlDict)"},
                              {"entry", "PATH", "keyword, or path through sub-dictionaries (a/b/keyword)"},
                              {"set", "VALUE", "new value in dictionary syntax, e.g. 0.5 or '(0 0 -9.81)'"},
                              {"remove", "", "remove the entry (e.g. a chamber's count before giving its solidFraction)"},
                              {"quiet", "", "no banner (for reading a value in scripts)"}},
                             false};
    // Reading a value in a script wants the value alone: skip the banner with -quiet.
    bool quiet = false;
    for (int i = 1; i < argc; ++i) quiet = quiet || std::string(argv[i]) == "-quiet";
    std::streambuf* saved = nullptr;
    if (quiet) saved = std::cout.rdbuf(nullptr);
    return core::runApplication(argc, argv, info, [&](const core::ArgList& args) {
        const auto file = args.casePath() / args.get("dict");
        core::Dictionary dict = core::Dictionary::readFile(file);
        const std::string path = args.get("entry");
        const auto slash = path.rfind('/');
        const std::string scopePath = slash == std::string::npos ? "" : path.substr(0, slash);
        const std::string keyword = slash == std::string::npos ? path : path.substr(slash + 1);
        core::Dictionary* scope = dict.findScope(scopePath);
        if (!scope) throw core::InputError({file.string(), 0}, path, "no sub-dictionary '" + scopePath + "' in this dictionary");
        if (args.found("remove")) {
            if (args.found("set")) throw core::InputError({file.string(), 0}, path, "give -set or -remove, not both");
            if (!scope->remove(keyword)) throw core::InputError({file.string(), 0}, path, "no such entry to remove");
            dict.writeFile(file, file.filename().string());
            std::cout << "Removed " << path << " from " << file.string() << '\n';
            return 0;
        }
        if (!args.found("set")) {
            if (!scope->found(keyword)) throw core::InputError({file.string(), 0}, path, "no such entry");
            const auto& entry = scope->entry(keyword);
            if (saved) std::cout.rdbuf(saved);
            if (entry.isDict()) std::cout << entry.subDict.front().toString();
            else {
                std::string text;
                for (const auto& t : entry.value) text += (text.empty() || text.back() == '(' || t.text == ")" ? "" : " ") + t.text;
                std::cout << text << '\n';
            }
            return 0;
        }
        std::optional<core::SourceLocation> where;
        if (scope->found(keyword) && !scope->entry(keyword).isDict()) where = scope->entry(keyword).where;
        scope->set(keyword, args.get("set"));
        // In place where the entry is one line of this file and the edit parses to the same
        // dictionary as the canonical form; else the canonical form.
        std::optional<std::string> text;
        // A file with an #include keeps the canonical rewrite, which writes the included entries
        // into it: cases are copied (caseSweep) without the files they include.
        if (where && where->file == file.string()) {
            const std::string original = core::readFileText(file).value_or("");
            if (original.find("#include") == std::string::npos) text = withValueReplaced(original, where->line, keyword, args.get("set"));
        }
        bool inPlace = false;
        if (text) {
            try {
                inPlace = core::Dictionary::parse(*text, file.string()).toString() == dict.toString();
            } catch (const core::InputError&) {
                inPlace = false;
            }
        }
        if (inPlace) core::writeFileAtomically(file, *text);
        else dict.writeFile(file, file.filename().string());
        std::cout << "Set " << path << " = " << args.get("set") << " in " << file.string() << (inPlace ? "" : " (rewritten in canonical form)") << '\n';
        return 0;
    });
}

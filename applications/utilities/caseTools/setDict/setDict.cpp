// setDict: reads or sets one entry of a case dictionary, through the dictionary writer.
//
// Description
//     Scripts (tutorials' Allrun in test mode, parameter sweeps) change dictionaries with this
//     rather than with sed: the file is parsed, the entry replaced (or added), and the file
//     written back atomically in canonical form. Sub-dictionary entries are addressed by a path,
//     e.g. quasiStatic/membraneDamping. Without -set it prints the entry's value; -remove
//     deletes the entry.
//
// Usage
//     setDict [-case DIR] -dict system/controlDict -entry quasiStatic/membraneDamping [-set VALUE | -remove]
#include <iostream>

#include "core/Application.hpp"
#include "core/Dictionary.hpp"

using namespace softgrain;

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
        scope->set(keyword, args.get("set"));
        const std::string object = file.filename().string();
        dict.writeFile(file, object);
        std::cout << "Set " << path << " = " << args.get("set") << " in " << file.string() << '\n';
        return 0;
    });
}

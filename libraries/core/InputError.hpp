#pragma once
// Errors in what the user gave us: a dictionary, a mesh, a particle file, a command line.
// Every such error names where it was found, so the message alone tells the user what to fix.
#include <stdexcept>
#include <string>

namespace softgrain::core {

struct SourceLocation {
    std::string file;
    int line = 0;   // 0 when the problem concerns the whole file
    std::string str() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
};

class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, std::string keyword, const std::string& message)
        : std::runtime_error(format(where, keyword, message)), where_(std::move(where)), keyword_(std::move(keyword)) {}

    const SourceLocation& where() const { return where_; }
    const std::string& keyword() const { return keyword_; }

private:
    static std::string format(const SourceLocation& where, const std::string& keyword, const std::string& message)
    {
        std::string text = where.str();
        if (!text.empty()) text += ": ";
        if (!keyword.empty()) text += "keyword '" + keyword + "': ";
        return text + message;
    }
    SourceLocation where_;
    std::string keyword_;
};

} // namespace softgrain::core

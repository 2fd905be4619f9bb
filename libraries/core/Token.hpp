#pragma once
// The lexical units of an OpenFOAM-syntax dictionary.
#include <string>
#include <vector>

#include "core/InputError.hpp"

namespace softgrain::core {

struct Token {
    enum class Kind { Word, Number, String, Punct, Directive };
    Kind kind;
    std::string text;   // a String's text without its quotes
    int line;
};

// Splits text into tokens, dropping // and /* */ comments. Throws InputError for an unterminated
// string or comment, naming the line where it opened.
std::vector<Token> tokenize(std::string_view text, const std::string& fileName);

} // namespace softgrain::core

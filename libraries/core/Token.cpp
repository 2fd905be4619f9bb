#include "core/Token.hpp"

#include <cctype>
#include <charconv>

namespace softgrain::core {
namespace {

bool isPunct(char c) { return c == '{' || c == '}' || c == '(' || c == ')' || c == ';' || c == '[' || c == ']'; }

bool looksLikeNumber(const std::string& s)
{
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc() && end == s.data() + s.size();
}

} // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& fileName)
{
    std::vector<Token> tokens;
    int line = 1;
    std::size_t i = 0;
    const std::size_t n = text.size();
    while (i < n) {
        const char c = text[i];
        if (c == '\n') { ++line; ++i; continue; }
        if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
        if (c == '/' && i + 1 < n && text[i + 1] == '/') {
            while (i < n && text[i] != '\n') ++i;
            continue;
        }
        if (c == '/' && i + 1 < n && text[i + 1] == '*') {
            const int opened = line;
            i += 2;
            while (i + 1 < n && !(text[i] == '*' && text[i + 1] == '/')) {
                if (text[i] == '\n') ++line;
                ++i;
            }
            if (i + 1 >= n) throw InputError({fileName, opened}, "", "unterminated comment: '/*' has no closing '*/'");
            i += 2;
            continue;
        }
        if (c == '"') {
            const int opened = line;
            std::string value;
            ++i;
            while (i < n && text[i] != '"') {
                if (text[i] == '\n') throw InputError({fileName, opened}, "", "unterminated string: '\"' has no closing '\"' on the same line");
                if (text[i] == '\\' && i + 1 < n) ++i;
                value += text[i++];
            }
            if (i >= n) throw InputError({fileName, opened}, "", "unterminated string: '\"' has no closing '\"'");
            ++i;
            tokens.push_back({Token::Kind::String, std::move(value), opened});
            continue;
        }
        if (isPunct(c)) {
            tokens.push_back({Token::Kind::Punct, std::string(1, c), line});
            ++i;
            continue;
        }
        std::string word;
        while (i < n && !std::isspace(static_cast<unsigned char>(text[i])) && !isPunct(text[i]) && text[i] != '"'
               && !(text[i] == '/' && i + 1 < n && (text[i + 1] == '/' || text[i + 1] == '*')))
            word += text[i++];
        Token::Kind kind = Token::Kind::Word;
        if (word.front() == '#') kind = Token::Kind::Directive;
        else if (looksLikeNumber(word)) kind = Token::Kind::Number;
        tokens.push_back({kind, std::move(word), line});
    }
    return tokens;
}

} // namespace softgrain::core

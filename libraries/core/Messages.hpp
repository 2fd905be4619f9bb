#pragma once
// Where a library's messages go: what it selected and set up (info lines: "Selecting ...",
// "Actuation: ...") and what the user must know (warnings). A value the caller owns and passes
// down: applications use standard() (both on stdout, in order with their own output), tests
// quiet(). Nothing process-wide.
#include <cstdio>
#include <string_view>

namespace softgrain::core {

class Messages {
public:
    [[nodiscard]] static Messages standard() { return Messages(stdout); }
    [[nodiscard]] static Messages quiet() { return Messages(nullptr); }

    // printf-style; the caller ends the line.
    void info(const char* format, ...) const __attribute__((format(printf, 2, 3)));
    // One line, "Warning: " before it.
    void warning(std::string_view line) const;

private:
    explicit Messages(std::FILE* out) : out_(out) {}
    std::FILE* out_;
};

} // namespace softgrain::core

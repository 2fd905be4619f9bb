#include "core/Messages.hpp"

#include <cstdarg>

namespace softgrain::core {

void Messages::info(const char* format, ...) const
{
    if (!out_) return;
    std::va_list args;
    va_start(args, format);
    std::vfprintf(out_, format, args);
    va_end(args);
}

void Messages::warning(std::string_view line) const
{
    if (out_) std::fprintf(out_, "Warning: %.*s\n", static_cast<int>(line.size()), line.data());
}

} // namespace softgrain::core

#pragma once
// The frame every application runs in: parse the command line, print the banner, run the body,
// and turn every error into a clear message and a non-zero exit status.
#include <functional>
#include <string>

#include "core/ArgList.hpp"

namespace softgrain::core {

// The code version (git describe at configure time).
std::string version();

// Exit status: the body's return value, 0 after -help, 1 after an input error, 2 after any
// other failure.
int runApplication(int argc, const char* const* argv, const AppInfo& info, const std::function<int(const ArgList&)>& body);

} // namespace softgrain::core

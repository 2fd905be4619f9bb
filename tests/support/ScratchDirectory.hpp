#pragma once
// Files a test writes go under <temporary folder>/softgrain-test-<process id>/<name>: a folder of
// this test process alone, so that two runs of the suite at once (two build trees, a developer
// beside CI) never write each other's files, and removed with everything in it when the process
// ends.
#include <filesystem>
#include <string>
#include <string_view>

#include <unistd.h>

namespace softgrain::testSupport {

// The folder <name> in this process's scratch root, emptied and created afresh.
inline std::filesystem::path scratchDirectory(std::string_view name)
{
    struct Root {
        std::filesystem::path path =
            std::filesystem::temp_directory_path() / ("softgrain-test-" + std::to_string(static_cast<long>(::getpid())));
        ~Root()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const Root root;
    const std::filesystem::path dir = root.path / std::string(name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

} // namespace softgrain::testSupport

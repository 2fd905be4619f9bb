#pragma once
// A lock file in the case directory, held while an application writes time directories: a
// second solver started on the same case refuses instead of interleaving its writes. A lock left
// by a process that no longer runs (killed) is taken over.
#include <filesystem>
#include <string>

namespace softgrain::core {

class CaseLock {
public:
    // Throws InputError naming the process that holds the lock.
    CaseLock(const std::filesystem::path& caseRoot, const std::string& application);
    ~CaseLock();
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

private:
    std::filesystem::path file_;
};

} // namespace softgrain::core

#include "core/CaseLock.hpp"

#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

#include "core/InputError.hpp"

namespace softgrain::core {

CaseLock::CaseLock(const std::filesystem::path& caseRoot, const std::string& application) : file_(caseRoot / ".softgrain.lock")
{
    for (int attempt = 0; attempt < 2; ++attempt) {
        const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
        if (fd >= 0) {
            const std::string text = std::to_string(::getpid()) + " " + application + "\n";
            const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
            ::close(fd);
            if (!written) {
                ::unlink(file_.c_str());   // an empty lock would name no holder
                throw InputError({file_.string(), 0}, "", "cannot write the case lock (disk full?)");
            }
            return;
        }
        if (errno != EEXIST) throw InputError({file_.string(), 0}, "", "cannot create the case lock (is the case writable?)");
        long pid = 0;
        std::string holder;
        std::ifstream(file_) >> pid >> holder;
        if (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM))
            throw InputError({file_.string(), 0}, "", "the case is in use by " + holder + " (process " + std::to_string(pid)
                                                          + "); wait for it to finish, or stop it, before starting " + application);
        std::filesystem::remove(file_);   // stale: its process is gone
    }
    throw InputError({file_.string(), 0}, "", "cannot take the case lock");
}

CaseLock::~CaseLock()
{
    std::error_code ignored;
    std::filesystem::remove(file_, ignored);
}

} // namespace softgrain::core

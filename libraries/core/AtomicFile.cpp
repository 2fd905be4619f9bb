#include "core/AtomicFile.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

#include "core/Dictionary.hpp"
#include "core/InputError.hpp"

namespace softgrain::core {
namespace {

// An open file descriptor, closed when it goes out of scope.
class Descriptor {
public:
    Descriptor(const std::filesystem::path& path, int flags, mode_t mode = 0) : fd_(::open(path.c_str(), flags | O_CLOEXEC, mode)) {}
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    ~Descriptor() { close(); }
    int get() const { return fd_; }
    bool valid() const { return fd_ >= 0; }
    // Closes now; false when close reports a failed write-back (NFS does that).
    bool close()
    {
        if (fd_ < 0) return true;
        const bool ok = ::close(fd_) == 0;
        fd_ = -1;
        return ok;
    }

private:
    int fd_;
};

bool syncRetrying(int fd)
{
    while (::fsync(fd) != 0)
        if (errno != EINTR) return false;
    return true;
}

std::string reason() { return std::strerror(errno); }

} // namespace

void syncFile(const std::filesystem::path& file)
{
    Descriptor fd(file, O_RDONLY);
    if (!fd.valid() || !syncRetrying(fd.get()))
        throw InputError({file.string(), 0}, "", "cannot flush the file to the disk (" + reason() + "; disk full?)");
}

void syncDirectory(const std::filesystem::path& directory)
{
    const std::filesystem::path dir = directory.empty() ? "." : directory;
    Descriptor fd(dir, O_RDONLY | O_DIRECTORY);
    if (!fd.valid()) throw std::system_error(errno, std::generic_category(), "cannot open directory " + dir.string() + " to flush it");
    if (!syncRetrying(fd.get()) && errno != EINVAL)
        throw InputError({dir.string(), 0}, "", "cannot flush the directory to the disk (" + reason() + ")");
}

void syncTree(const std::filesystem::path& directory)
{
    for (const auto& item : std::filesystem::recursive_directory_iterator(directory)) {
        if (item.is_symlink()) continue;
        if (item.is_regular_file()) syncFile(item.path());
        else if (item.is_directory()) syncDirectory(item.path());
    }
    syncDirectory(directory);
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view text)
{
    const std::filesystem::path temporary = file.string() + ".tmp-" + std::to_string(::getpid());
    const auto failed = [&](const std::string& what) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        return InputError({file.string(), 0}, "", what);
    };
    {
        Descriptor out(temporary, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (!out.valid()) throw InputError({file.string(), 0}, "", "cannot write (is the directory there and writable?)");
        for (std::size_t done = 0; done < text.size();) {
            const ssize_t n = ::write(out.get(), text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) throw failed("write failed (" + reason() + "; disk full?); the previous file is kept");
            done += static_cast<std::size_t>(n);
        }
        // The data on the disk before the name: a power loss never leaves a renamed empty file.
        if (!syncRetrying(out.get()) || !out.close())
            throw failed("write failed (" + reason() + "; disk full?); the previous file is kept");
    }
    std::filesystem::rename(temporary, file);
    syncDirectory(file.parent_path());
}

} // namespace softgrain::core

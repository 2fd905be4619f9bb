#pragma once
// Durable writes. A rename makes a new file visible at once, but its data may still sit in the
// page cache: after a power loss the new name can point at an empty or partial file. So every
// atomic write flushes the file's data before the rename (syncFile) and the directory after it
// (syncDirectory), which makes the rename itself durable. One fsync per file and one per
// directory. writeFileAtomically does both.
#include <filesystem>
#include <string_view>

namespace softgrain::core {

// Writes text to a file atomically: a temporary file beside it, flushed, renamed into place, and
// the directory flushed.
void writeFileAtomically(const std::filesystem::path& file, std::string_view text);

// fsync of a regular file's data. Throws InputError naming the file when the disk refuses it
// (EIO, ENOSPC: the data did not reach the disk).
void syncFile(const std::filesystem::path& file);
// fsync of a directory, so that the entries renamed or created in it are on the disk. A file
// system that cannot sync directories (EINVAL) is not an error.
void syncDirectory(const std::filesystem::path& directory);
// syncFile for every regular file below a directory, then syncDirectory for it and every folder
// below it: for a directory filled by any writer (a copy, a library) before it is renamed.
void syncTree(const std::filesystem::path& directory);

} // namespace softgrain::core

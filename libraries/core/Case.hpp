#pragma once
// A case directory: system/ and constant/ dictionaries, numbered time directories, and the rules
// for writing a time directory so that an interrupted write never leaves a broken one.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace softgrain::core {

struct TimeDirectory {
    double value;
    std::string name;
};

class Case {
public:
    explicit Case(std::filesystem::path root);

    const std::filesystem::path& root() const { return root_; }
    std::filesystem::path system(const std::string& name) const { return root_ / "system" / name; }
    std::filesystem::path constant(const std::string& name) const { return root_ / "constant" / name; }
    std::filesystem::path time(const std::string& name) const { return root_ / name; }

    // Time directories sorted by value: folders whose name is a number. Half-written ones (the
    // hidden temporaries of writeTime) never appear.
    std::vector<TimeDirectory> times() const;
    std::optional<TimeDirectory> latestTime() const;
    // Throws InputError listing the available times when name is not one of them.
    TimeDirectory findTime(const std::string& name) const;

    // The canonical directory name of a time value: shortest decimal that reads back exactly
    // at 12 significant digits ("0", "0.5", "1e-05").
    static std::string timeName(double value);

    // Writes a time directory atomically: `write` fills a hidden temporary directory, which is
    // then renamed into place. A previous directory of the same name is replaced only after the
    // new one is complete.
    // Every file is flushed to the disk before the rename and the case directory after it, so
    // that a power loss cannot leave a time directory of empty files (core/AtomicFile.hpp).
    void writeTime(const std::string& name, const std::function<void(const std::filesystem::path&)>& write) const;
    // Removes a time directory: renamed out of sight first, so that an interrupted removal
    // never leaves a partial time directory visible.
    void removeTime(const std::string& name) const;

private:
    std::filesystem::path root_;
};

} // namespace softgrain::core

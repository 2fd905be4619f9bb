// Cost of durable atomic writes (core/AtomicFile.hpp): a solver-sized time directory written
// with core::Case::writeTime and core::writeFileAtomically (fsync of every file before its
// rename, of the directory after it), against the same bytes written and renamed without any
// fsync, alternating in one process so that a shared machine's noise hits both alike.
//
// Build and run by hand (from the project root; the case goes to DIR, default ./atomicWriteBench):
//   g++ -std=c++20 -O2 -fopenmp -Ilibraries -I/usr/include/eigen3 -DSOFTGRAIN_VERSION='"bench"' \
//       benchmarks/core/atomicWriteBenchmark.cpp libraries/core/*.cpp -o /tmp/atomicWriteBenchmark
//   /tmp/atomicWriteBenchmark [DIR] [repeats]
// Prints the median time of one time directory each way and their ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/Case.hpp"
#include "core/Dictionary.hpp"

namespace {

namespace fs = std::filesystem;

// The files of a time directory of the tutorials' size (membrane ~150 kB text, fem.state
// ~190 kB, a few hundred particles).
const std::vector<std::pair<std::string, std::string>>& timeDirectoryFiles()
{
    static const std::vector<std::pair<std::string, std::string>> files{
        {"membrane", std::string(150'000, 'm')}, {"fem.state", std::string(190'000, 'f')},
        {"particles", std::string(40'000, 'p')}, {"dem.state", std::string(60'000, 'd')}, {"solverState", std::string(450, 's')}};
    return files;
}

double durable(const softgrain::core::Case& theCase, const std::string& name)
{
    const auto start = std::chrono::steady_clock::now();
    theCase.writeTime(name, [](const fs::path& dir) {
        for (const auto& [file, text] : timeDirectoryFiles()) softgrain::core::writeFileAtomically(dir / file, text);
    });
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What writeTime and writeFileAtomically did before: the same renames, no fsync.
double volatileWrite(const fs::path& root, const std::string& name)
{
    const auto start = std::chrono::steady_clock::now();
    const fs::path temporary = root / ("." + name + ".writing");
    fs::create_directories(temporary);
    for (const auto& [file, text] : timeDirectoryFiles()) {
        const fs::path part = temporary / (file + ".tmp");
        {
            std::ofstream out(part, std::ios::binary);
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
        }
        fs::rename(part, temporary / file);
    }
    fs::rename(temporary, root / name);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char* argv[])
{
    const fs::path root = argc > 1 ? argv[1] : "atomicWriteBench";
    const int repeats = argc > 2 ? std::stoi(argv[2]) : 20;
    fs::remove_all(root);
    fs::create_directories(root);
    const softgrain::core::Case theCase(root);
    std::vector<double> withSync, without;
    for (int i = 0; i < repeats; ++i) {
        withSync.push_back(durable(theCase, "d" + std::to_string(i)));
        without.push_back(volatileWrite(root, "v" + std::to_string(i)));
    }
    fs::remove_all(root);
    const double a = median(withSync), b = median(without);
    std::printf("time directory of %zu files: durable (fsync) %.2f ms, without fsync %.2f ms, ratio %.1f (median of %d each)\n",
                timeDirectoryFiles().size(), 1e3 * a, 1e3 * b, a / b, repeats);
    return 0;
}

// A main for a libFuzzer target without libFuzzer: feeds it every file of the folders (or the
// files) given, once each, so that the committed corpus - the seeds and every input that once
// crashed a reader - is a plain regression test for any compiler. An input that crashes ends
// the process (under the sanitizers with their report); an exception other than the one the
// target catches escapes as a failure too.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char* argv[])
{
    namespace fs = std::filesystem;
    std::vector<fs::path> inputs;
    for (int i = 1; i < argc; ++i) {
        const fs::path given = argv[i];
        if (fs::is_directory(given)) {
            for (const auto& item : fs::recursive_directory_iterator(given))
                if (item.is_regular_file()) inputs.push_back(item.path());
        } else if (fs::is_regular_file(given)) {
            inputs.push_back(given);
        } else {
            std::fprintf(stderr, "replayCorpus: %s: no such file or folder\n", argv[i]);
            return 2;
        }
    }
    if (inputs.empty()) {
        std::fprintf(stderr, "replayCorpus: no input files (usage: %s CORPUS_DIR_OR_FILE...)\n", argv[0]);
        return 2;
    }
    std::sort(inputs.begin(), inputs.end());
    for (const auto& file : inputs) {
        std::ifstream in(file, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        if (!in && !in.eof()) {
            std::fprintf(stderr, "replayCorpus: cannot read %s\n", file.string().c_str());
            return 2;
        }
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    std::printf("replayCorpus: %zu inputs, none crashed\n", inputs.size());
    return 0;
}

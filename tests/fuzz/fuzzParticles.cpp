// libFuzzer target: the readers of a time directory's state - <time>/particles and
// <time>/membrane (text) and the binary restart states <time>/dem.state and <time>/fem.state -
// must reject any malformed file with core::InputError and never crash, hang or leak. Every
// input goes to all four readers: each checks its own header first, so the seeds of one kind
// exercise that reader and are refused quickly by the others.
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "core/InputError.hpp"
#include "coupling/DemStateFile.hpp"
#include "coupling/FemStateFile.hpp"
#include "io/StateFiles.hpp"

namespace {

template <class Read> void expectOnlyInputErrors(Read read)
{
    try {
        read();
    } catch (const softgrain::core::InputError&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace softgrain;
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    // Three materials as in a case; the post-processing utilities pass no limit at all.
    for (const std::size_t materials : {std::size_t{3}, std::numeric_limits<std::size_t>::max()})
        expectOnlyInputErrors([&] {
            std::istringstream in(bytes);
            (void)io::readParticles(in, "fuzz/particles", materials);
        });
    // The seeds' membranes have two nodes; another count is refused before the rows are read.
    expectOnlyInputErrors([&] {
        std::istringstream in(bytes);
        (void)io::readMembrane(in, "fuzz/membrane", 2);
    });
    expectOnlyInputErrors([&] { (void)coupling::parseDemState(bytes, "fuzz/dem.state"); });
    expectOnlyInputErrors([&] { (void)coupling::parseFemState(bytes, "fuzz/fem.state"); });
    return 0;
}

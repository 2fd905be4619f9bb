// libFuzzer target: the .msh reader must reject any malformed file with core::InputError and
// never crash, hang or leak.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/InputError.hpp"
#include "mesh/MshReader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        (void)softgrain::mesh::readMsh(in, "fuzz.msh");
    } catch (const softgrain::core::InputError&) {
    }
    return 0;
}

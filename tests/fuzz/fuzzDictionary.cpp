// libFuzzer target: the dictionary parser and its typed look-ups must never crash, hang or leak,
// whatever the bytes; malformed input may only throw core::InputError.
#include <cstdint>
#include <string>

#include "core/Dictionary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto dict = softgrain::core::Dictionary::parse(text, "fuzz");
        for (const auto& keyword : dict.keywords()) {
            try { dict.get<double>(keyword); } catch (const softgrain::core::InputError&) {}
            try { dict.get<std::vector<double>>(keyword); } catch (const softgrain::core::InputError&) {}
            try { dict.get<Eigen::Vector3d>(keyword); } catch (const softgrain::core::InputError&) {}
            try { dict.subDict(keyword).checkAllRead(); } catch (const softgrain::core::InputError&) {}
        }
        (void)dict.toString();
        try { dict.checkAllRead(); } catch (const softgrain::core::InputError&) {}
    } catch (const softgrain::core::InputError&) {
    }
    return 0;
}

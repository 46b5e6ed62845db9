// libFuzzer target: the scene-file loader (json::parse, then read_scene) on
// arbitrary bytes (fuzz_checks.hpp). Built and run by .ci/fuzz.
#include "fuzz_checks.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)aobest::fuzz::check_scene(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}

#pragma once
// Shared by the fuzz targets: each feeds libFuzzer's bytes to the same parser the program uses.
// InputError is the parsers' one way to refuse input; anything else escaping (another exception,
// a crash, a leak, undefined behaviour, a hang) is a bug libFuzzer reports.
#include "phong/core/diagnostics.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace phong::fuzz {

// Where the targets pretend their input lives: a folder that does not exist, so no file named
// inside an input (an OBJ, a preset, an MTL) is ever read from the machine.
inline constexpr const char* kNowhere = "/nonexistent-phong-fuzz";

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Runs `parse`, accepting InputError as the answer to bad input.
template <typename Parse>
int refuseOrAccept(Parse parse) {
    try {
        parse();
    } catch (const InputError&) {
    }
    return 0;
}

} // namespace phong::fuzz

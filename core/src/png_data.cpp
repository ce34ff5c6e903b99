#include "png_data.h"

#include "phong/core/diagnostics.h"

#include <array>
#include <cstdint>
#include <vector>
#include <zlib.h>

namespace phong {
namespace {

std::uint32_t be32(std::string_view bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
}

// The bytes a PNG's image data inflates to: each row of each pass its filter byte and its pixels.
std::uint64_t inflatedSize(std::uint64_t w, std::uint64_t h, std::uint64_t bitsPerPixel, bool interlaced) {
    const auto rows = [&](std::uint64_t pw, std::uint64_t ph) { return pw == 0 ? 0 : ph * (1 + (pw * bitsPerPixel + 7) / 8); };
    if (!interlaced) return rows(w, h);
    // Adam7: each pass's first column and row, and its steps.
    constexpr std::array<std::uint64_t, 7> x0{0, 4, 0, 2, 0, 1, 0}, y0{0, 0, 4, 0, 2, 0, 1}, dx{8, 8, 4, 4, 2, 2, 1},
        dy{8, 8, 8, 4, 4, 2, 2};
    std::uint64_t total = 0;
    for (std::size_t p = 0; p < 7; ++p) {
        const std::uint64_t pw = w > x0[p] ? (w - x0[p] + dx[p] - 1) / dx[p] : 0;
        const std::uint64_t ph = h > y0[p] ? (h - y0[p] + dy[p] - 1) / dy[p] : 0;
        total += rows(pw, ph);
    }
    return total;
}

} // namespace

void checkPngDataFitsItsHeader(std::string_view bytes, const std::string& file) {
    static constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
    if (bytes.size() < 33 || bytes.substr(0, 8) != kSignature || bytes.substr(12, 4) != "IHDR") return;
    const std::uint64_t w = be32(bytes, 16), h = be32(bytes, 20);
    const unsigned depth = static_cast<unsigned char>(bytes[24]), colourType = static_cast<unsigned char>(bytes[25]);
    const bool interlaced = bytes[28] != 0;
    const unsigned samples = colourType == 2 ? 3 : colourType == 4 ? 2 : colourType == 6 ? 4 : 1; // 0 grey, 3 palette
    const std::uint64_t expected = inflatedSize(w, h, std::uint64_t{samples} * depth, interlaced);
    // Slack for the encoders that write a little past the image (libpng reads on with a warning):
    // twice the image and a mebibyte, which holds what any decoder is asked to spend to a multiple
    // of the image it declares.
    const std::uint64_t allowed = 2 * expected + (1u << 20);

    z_stream z{};
    if (inflateInit(&z) != Z_OK) return;
    std::array<unsigned char, 1 << 16> scratch; // what the stream inflates to is counted, not kept
    std::uint64_t inflated = 0;
    bool past = false, ended = false;
    for (std::size_t at = 8; at + 12 <= bytes.size() && !past && !ended;) {
        const std::uint32_t length = be32(bytes, at);
        const std::string_view type = bytes.substr(at + 4, 4);
        if (length > bytes.size() - at - 12) break; // a chunk past the end: stb says so
        if (type == "CgBI") break;                  // Apple's PNG: raw deflate, stb's own path
        if (type == "IEND") break;
        if (type == "IDAT") {
            z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + at + 8));
            z.avail_in = length;
            do { // until this chunk is consumed and nothing is pending (the buffer was not filled)
                z.next_out = scratch.data();
                z.avail_out = static_cast<uInt>(scratch.size());
                const int status = inflate(&z, Z_NO_FLUSH);
                inflated += scratch.size() - z.avail_out;
                past = inflated > allowed;
                // The end, or a broken stream (the decoder reports it); Z_BUF_ERROR: wants more input.
                ended = status == Z_STREAM_END || (status != Z_OK && status != Z_BUF_ERROR);
                if (status == Z_BUF_ERROR) break;
            } while (!past && !ended && (z.avail_in > 0 || z.avail_out == 0));
        }
        at += 12 + std::size_t{length};
    }
    inflateEnd(&z);
    if (past)
        throw InputError(located(file, "its image data inflates to more than twice the " + std::to_string(w) + "x" +
                                           std::to_string(h) + " texels its header declares (" + std::to_string(expected) +
                                           " bytes, and a mebibyte): not read"));
}

} // namespace phong

#include "phong/core/radiance_hdr.h"

#include "phong/core/diagnostics.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace phong {
namespace {

// A cursor over the file's bytes that never reads past the end.
struct Reader {
    std::string_view bytes;
    std::size_t at = 0;

    std::size_t left() const { return bytes.size() - at; }
    std::uint8_t next() { return static_cast<std::uint8_t>(bytes[at++]); }
    // The next line without its '\n'; false at the end of the file.
    bool line(std::string_view& out) {
        const std::size_t end = bytes.find('\n', at);
        if (end == std::string_view::npos) return false;
        out = bytes.substr(at, end - at);
        at = end + 1;
        return true;
    }
};

glm::vec3 fromRgbe(const std::array<std::uint8_t, 4>& rgbe) {
    if (rgbe[3] == 0) return glm::vec3(0.0f);
    const float scale = std::ldexp(1.0f, static_cast<int>(rgbe[3]) - (128 + 8));
    return glm::vec3(rgbe[0], rgbe[1], rgbe[2]) * scale;
}

// One scanline in the new run-length encoding: four channel runs, each exactly `width` long.
// Returns an empty string or what is wrong with it.
std::string readRunLengthScanline(Reader& in, int width, std::vector<std::array<std::uint8_t, 4>>& line) {
    for (int channel = 0; channel < 4; ++channel) {
        int x = 0;
        while (x < width) {
            if (in.left() < 1) return "it ends inside the scanline";
            int count = in.next();
            if (count > 128) { // a run: one value, count - 128 times
                count -= 128;
                if (count > width - x) return "a run goes past the scanline's end";
                if (in.left() < 1) return "it ends inside the scanline";
                const std::uint8_t value = in.next();
                for (int k = 0; k < count; ++k) line[static_cast<std::size_t>(x++)][static_cast<std::size_t>(channel)] = value;
            } else { // a dump: count values as they are
                if (count == 0) return "a run of length 0";
                if (count > width - x) return "a run goes past the scanline's end";
                if (in.left() < static_cast<std::size_t>(count)) return "it ends inside the scanline";
                for (int k = 0; k < count; ++k) line[static_cast<std::size_t>(x++)][static_cast<std::size_t>(channel)] = in.next();
            }
        }
    }
    return {};
}

} // namespace

bool isRadianceHdr(std::string_view bytes) { return bytes.starts_with("#?RADIANCE\n") || bytes.starts_with("#?RGBE\n"); }

RadianceImage decodeRadianceHdr(std::string_view bytes, const std::string& file, int maxWidth, int maxHeight) {
    if (!isRadianceHdr(bytes)) throw InputError(located(file, "not a Radiance .hdr file (no #?RADIANCE line)"));
    Reader in{bytes};
    std::string_view line;
    in.line(line);
    bool rgbe = false;
    while (true) {
        if (!in.line(line)) throw InputError(located(file, "the .hdr header never ends (no empty line before the size)"));
        if (line.empty()) break;
        if (line.starts_with("FORMAT=")) {
            if (line != "FORMAT=32-bit_rle_rgbe")
                throw InputError(located(file, "the .hdr format " + std::string(line.substr(7)) + " is not read (only 32-bit_rle_rgbe)"));
            rgbe = true;
        }
    }
    if (!rgbe) throw InputError(located(file, "the .hdr header names no FORMAT=32-bit_rle_rgbe"));
    if (!in.line(line)) throw InputError(located(file, "the .hdr file ends before its size line"));
    int height = 0, width = 0, consumed = 0;
    const std::string sizeLine(line.substr(0, 64));
    if (std::sscanf(sizeLine.c_str(), "-Y %d +X %d%n", &height, &width, &consumed) != 2 || consumed != static_cast<int>(line.size()))
        throw InputError(located(file, "the .hdr size line \"" + sizeLine + "\" is not \"-Y height +X width\" (other orientations are not read)"));
    if (width < 1 || height < 1 || width > maxWidth || height > maxHeight)
        throw InputError(located(file, std::to_string(width) + "x" + std::to_string(height) + " texels: an environment is 2x1 to " +
                                           std::to_string(maxWidth) + "x" + std::to_string(maxHeight)));
    // Every scanline takes at least 4 bytes: a file shorter than that is refused before a texel
    // is allocated.
    if (in.left() < 4u * static_cast<std::size_t>(height))
        throw InputError(located(file, "the .hdr file ends before its " + std::to_string(height) + " scanlines"));

    RadianceImage image{width, height, std::vector<glm::vec3>(static_cast<std::size_t>(width) * static_cast<std::size_t>(height))};
    std::vector<std::array<std::uint8_t, 4>> scanline(static_cast<std::size_t>(width));
    const bool encodable = width >= 8 && width < 32768; // the run-length encoding's own range
    for (int y = 0; y < height; ++y) {
        const auto where = [&](const std::string& what) {
            return located(file, "scanline " + std::to_string(y + 1) + " of " + std::to_string(height) + ": " + what);
        };
        if (in.left() < 4) throw InputError(where("the file ends before it"));
        const auto b = [&](std::size_t k) { return static_cast<std::uint8_t>(bytes[in.at + k]); };
        const bool runLength = encodable && b(0) == 2 && b(1) == 2 && (b(2) & 0x80) == 0;
        if (runLength) {
            if (((b(2) << 8) | b(3)) != width) throw InputError(where("its run-length header gives another width"));
            in.at += 4;
            if (const std::string what = readRunLengthScanline(in, width, scanline); !what.empty()) throw InputError(where(what));
        } else {
            if (in.left() < 4u * static_cast<std::size_t>(width)) throw InputError(where("the file ends inside it"));
            for (auto& texel : scanline)
                for (auto& byte : texel) byte = in.next();
        }
        for (int x = 0; x < width; ++x)
            image.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
                fromRgbe(scanline[static_cast<std::size_t>(x)]);
    }
    return image;
}

} // namespace phong

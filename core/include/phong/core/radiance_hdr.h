#pragma once
// Radiance .hdr (RGBE) images, read by a reader of our own rather than stb_image's: stb 2.27
// loops for ever on a run of length 0 and reads a missing scanline as black. Every byte read
// here is checked against the file's end, so a broken file is refused naming the scanline.
#include <glm/vec3.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace phong {

struct RadianceImage {
    int width = 0, height = 0;
    std::vector<glm::vec3> texels; // row-major, row 0 at the top, linear radiance
};

// Whether the bytes start as a Radiance file does ("#?RADIANCE" or "#?RGBE").
bool isRadianceHdr(std::string_view bytes);

// The image (32-bit_rle_rgbe, "-Y height +X width" orientation, flat or run-length encoded
// scanlines; RGBE decoded as stb_image and Radiance's ldexp rule), refused with an InputError
// naming `file` when it is not one or is larger than maxWidth x maxHeight. Decodes nothing
// before the size is checked.
RadianceImage decodeRadianceHdr(std::string_view bytes, const std::string& file, int maxWidth, int maxHeight);

} // namespace phong

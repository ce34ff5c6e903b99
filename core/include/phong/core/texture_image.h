#pragma once
// The images a material's maps name, decoded once and shared: the renderer uploads them, the CPU
// reference samples them the same way (sampleMap), so the analytic tests, the pixel inspector
// and the fit see the textured material the GPU draws.
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phong {

inline constexpr int kMaxTextureSide = 16384;
// A file declaring more than kAlwaysDecodedTexels texels must have a byte for every
// kTexelsPerByteAtMost of them (more than any encoding packs): texture_image.cpp says why.
inline constexpr std::uint64_t kAlwaysDecodedTexels = 4096ull * 4096ull, kTexelsPerByteAtMost = 1024;
// The image files a map can name, as the file browser and a drop onto the window tell them apart.
inline constexpr std::string_view kTextureImageExtensions[] = {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".gif"};

struct TextureImage {
    int width = 0, height = 0;
    int channels = 0;               // in the file: 1 grey, 2 grey and alpha, 3 RGB, 4 RGBA
    std::vector<std::uint8_t> rgba; // 4 bytes per texel, row 0 at the bottom (v = 0), as GL reads it
    std::size_t bytes() const { return rgba.size(); }
};

// PNG (every bit depth; 16-bit is read as 8), JPEG, TGA, BMP and a GIF's first frame, through
// readInputFile (regular files only, the texture cap). InputError naming the file and the problem
// ("not a readable image: ...", "20000x10 texels: more than 16384 a side").
// An image whose texels would take more than `maxDecodedBytes` (4 per texel) is refused from its
// header, before it is decoded.
TextureImage loadTextureImage(const std::filesystem::path& path, std::uint64_t maxDecodedBytes = UINT64_MAX);
TextureImage decodeTextureImage(std::string_view bytes, const std::string& file, std::uint64_t maxDecodedBytes = UINT64_MAX);

// The memory the decoded images of one TextureLibrary may take together (the GPU's cap,
// kMaxTextureMemoryBytes, counts their uploaded copies): 100 materials naming a 4096x4096 PNG
// each once held 7.4 GB while the GPU cap held.
inline constexpr std::uint64_t kMaxDecodedTextureBytes = 1024ull * 1024ull * 1024ull;

// PNG bytes of `height` rows of `width` texels of `channels` bytes each (3 RGB, 4 RGBA), the top
// row first, as files hold them; empty when stb_image_write cannot encode them.
std::string encodePng(int width, int height, int channels, const std::uint8_t* topRowFirst);

// A map's image as glTF and the web hold images, PNG or JPEG: the file's own bytes when it is one
// (or the bytes inside a glTF file; a PNG without its colour-space chunks), else decoded and
// encoded again as an RGBA PNG (TGA, BMP, GIF, ..., a PNG-named file of another kind): `converted`
// says which. InputError as loadTextureImage's.
struct WebImage {
    std::string bytes;
    std::string mimeType; // "image/png" or "image/jpeg"
    bool converted = false;
};
WebImage webImage(const std::string& path);
// PNG bytes without their iCCP, cHRM and gAMA chunks: glTF's images are sRGB by definition, and
// the Khronos validator warns (IMAGE_FEATURES_UNSUPPORTED) on a colour profile; every other chunk
// as it was. Bytes that are not whole PNG chunks come back unchanged.
std::string withoutColourSpaceChunks(const std::string& png);

// The images of a scene's maps, by path, each loaded once however many materials name it; one
// that cannot be read is remembered with its problem, so it is reported once and not retried
// until reload().
class TextureLibrary {
public:
    // `maxBytes`: what the decoded images may take together; an image past it is refused from
    // its header, before it is decoded, with a problem that says so.
    explicit TextureLibrary(std::uint64_t maxBytes = kMaxDecodedTextureBytes) : maxBytes_(maxBytes) {}
    // nullptr when the image cannot be read; problem() says why.
    std::shared_ptr<const TextureImage> get(const std::string& path);
    std::string problem(const std::string& path) const;
    // Whether the image at `path` holds a normal map (looksLikeNormalMap, normal_maps.h), worked
    // out once per image; false when it cannot be read.
    bool holdsNormalMap(const std::string& path);
    void reload() {
        entries_.clear();
        bytes_ = 0;
    }
    std::uint64_t decodedBytes() const { return bytes_; } // of the images held
    // Adds an image made in memory under `path` (tests, images made at test time).
    void put(const std::string& path, TextureImage image);

private:
    struct Entry {
        std::shared_ptr<const TextureImage> image;
        std::string problem;
        int normalMap = -1; // holdsNormalMap: -1 not worked out yet
    };
    std::map<std::string, Entry> entries_;
    std::uint64_t maxBytes_;
    std::uint64_t bytes_ = 0;
};

// Bilinear: colour texels decoded from sRGB first, then filtered, as an sRGB texture is.
enum class TextureFilter { Nearest, Bilinear };

// The value a map gives at texture coordinates `uv`, as the shaders compute it with the GL's
// sampler at the base level: -s and -o applied (uv * scale + offset), wrapped (or clamped with
// -clamp on), the texel or texels read; colour maps decoded from sRGB to linear per texel before
// filtering (as an sRGB texture is), scalar maps read linearly from their -imfchan channel and
// replicated into rgb; then -mm (base + gain * value).
glm::vec3 sampleMap(const TextureImage& image, const TextureMap& map, bool colour, const TexCoordSets& uv, TextureFilter filter);

// How a texel is read: a colour map's sRGB colour decoded to linear, a scalar map's -imfchan
// channel (replicated into rgb), the raw linear rgb (a normal map's vector, 0..1 per axis), or a
// colour map given an -imfchan: that one channel as a grey, r, g and b decoded from sRGB as the
// colour is and the alpha linear as alpha is (what the GL's sRGB texture gives; glTF's
// specularTexture is its alpha).
enum class TexelRead { Colour, Scalar, Rgb, ColourChannel };
// The filtered texels at coordinates `st` already scaled and offset (-clamp applied here), with
// no -mm: what sampleMap and the normal and bump maps read.
glm::vec3 sampleTexels(const TextureImage& image, const TextureMap& map, TexelRead read, glm::vec2 st, TextureFilter filter);

// Every map of `material` at `uv` applied by the MTL rule (texture_map.h): the material the
// equation uses at that point. Maps whose image cannot be read (or a mesh without texture
// coordinates) leave their term as it is. Bump and normal maps change the normal, not this.
// `vertexColour` multiplies Oa and Od with their maps (before the metalness), as the renderer does.
Material materialAt(const Material& material, const TexCoordSets& uv, TextureLibrary& textures, TextureFilter filter,
                    glm::vec3 vertexColour = glm::vec3(1.0f));
// The occlusion map's value at uv (texture_map.h: it multiplies the indirect light), 1 where the
// material has none or its image cannot be read.
float occlusionAt(const Material& material, const TexCoordSets& uv, TextureLibrary& textures, TextureFilter filter);

} // namespace phong

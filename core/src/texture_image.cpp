#include "phong/core/texture_image.h"
#include "phong/core/gltf.h"
#include "phong/core/gltf_materials.h"

#include "phong/core/input_file.h"
#include "phong/core/normal_maps.h"
#include "png_data.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <glm/common.hpp>
#include <glm/trigonometric.hpp>
#include <stb_image.h>
#include <stb_image_write.h>

namespace phong {
namespace {

// sRGB's transfer function, decoded: what the GL does for an sRGB texture's texel.
float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

// The channel of a texel a scalar map reads. Luminance with Rec. 709's weights (what -imfchan l
// names, and a colour image's default); a grey image's default is its one channel, exactly.
float channelOf(const std::uint8_t* texel, MapChannel channel, int fileChannels) {
    const auto c = [&](int i) { return static_cast<float>(texel[i]) / 255.0f; };
    switch (channel) {
    case MapChannel::Red: return c(0);
    case MapChannel::Green: return c(1);
    case MapChannel::Blue: return c(2);
    case MapChannel::Matte: return c(3);
    case MapChannel::Depth: return c(0); // images carry no depth: z reads the first channel
    case MapChannel::Luminance: break;
    case MapChannel::Default:
        if (fileChannels <= 2) return c(0);
        break;
    }
    return 0.2126f * c(0) + 0.7152f * c(1) + 0.0722f * c(2);
}

glm::vec3 texelValue(const TextureImage& image, int x, int y, TexelRead read, MapChannel channel) {
    const std::uint8_t* t = &image.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4];
    const auto c = [&](int i) { return static_cast<float>(t[i]) / 255.0f; };
    switch (read) {
    case TexelRead::Colour: return {srgbToLinear(c(0)), srgbToLinear(c(1)), srgbToLinear(c(2))};
    case TexelRead::Rgb: return {c(0), c(1), c(2)};
    case TexelRead::ColourChannel: {
        const glm::vec3 decoded(srgbToLinear(c(0)), srgbToLinear(c(1)), srgbToLinear(c(2)));
        switch (channel) {
        case MapChannel::Green: return glm::vec3(decoded.g);
        case MapChannel::Blue: return glm::vec3(decoded.b);
        case MapChannel::Matte: return glm::vec3(c(3));
        case MapChannel::Luminance:
        case MapChannel::Default: return glm::vec3(0.2126f * decoded.r + 0.7152f * decoded.g + 0.0722f * decoded.b);
        case MapChannel::Red:
        case MapChannel::Depth: break;
        }
        return glm::vec3(decoded.r);
    }
    case TexelRead::Scalar: break;
    }
    return glm::vec3(channelOf(t, channel, image.channels));
}

// A texel index along one axis of `size` texels: wrapped (GL_REPEAT) or clamped to the edge.
int texelIndex(int i, int size, bool clamp) {
    if (clamp) return std::clamp(i, 0, size - 1);
    const int m = i % size;
    return m < 0 ? m + size : m;
}

// A PNG's size as its header says (IHDR, the first chunk), for the message when stb_image cannot
// read the file: it gives up on images past its own size limit with "unknown image type".
std::optional<std::pair<std::uint32_t, std::uint32_t>> pngHeaderSize(std::string_view bytes) {
    if (encodedImageExtension(bytes) != ".png" || bytes.size() < 24 || bytes.substr(12, 4) != "IHDR") return std::nullopt;
    const auto be32 = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
        return v;
    };
    return std::pair{be32(16), be32(20)};
}

std::string sizeProblem(std::uint64_t w, std::uint64_t h) {
    return std::to_string(w) + "x" + std::to_string(h) + " texels: more than " + std::to_string(kMaxTextureSide) + " a side";
}

std::string truncatedProblem(std::uint64_t have, std::uint64_t need) {
    return "holds " + std::to_string(have) + " of the " + std::to_string(need) + " bytes of texels its header declares";
}

// Binary PGM (P5) and PPM (P6) at 8 or 16 bits a channel (big-endian, any maximum value), read
// here: stb_image 2.27 reads a 16-bit one with its 8-bit routine and then as 16-bit (a heap
// over-read), and takes a file without its texels. Netpbm's rules: the magic, then width, height
// and maximum value separated by whitespace and # comments, one whitespace byte, the texels.
std::optional<TextureImage> decodePnm(std::string_view bytes, const std::string& file) {
    if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '6')) return std::nullopt;
    const int channels = bytes[1] == '5' ? 1 : 3;
    std::size_t at = 2;
    const auto number = [&](const char* what) -> std::uint64_t {
        while (at < bytes.size()) {
            if (bytes[at] == '#') {
                while (at < bytes.size() && bytes[at] != '\n') ++at;
            } else if (std::isspace(static_cast<unsigned char>(bytes[at]))) {
                ++at;
            } else {
                break;
            }
        }
        std::uint64_t v = 0;
        const std::size_t start = at;
        while (at < bytes.size() && bytes[at] >= '0' && bytes[at] <= '9' && v < (1ull << 40)) v = v * 10 + static_cast<std::uint64_t>(bytes[at++] - '0');
        if (at == start) throw InputError(located(file, std::string("not a readable image: its PNM header has no ") + what));
        return v;
    };
    const std::uint64_t w = number("width"), h = number("height"), maxValue = number("maximum value");
    if (w == 0 || h == 0) throw InputError(located(file, "not a readable image: " + std::to_string(w) + "x" + std::to_string(h) + " texels"));
    if (w > kMaxTextureSide || h > kMaxTextureSide) throw InputError(located(file, sizeProblem(w, h)));
    if (maxValue == 0 || maxValue > 65535) throw InputError(located(file, "a maximum value of " + std::to_string(maxValue) + " (1 to 65535)"));
    if (at >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[at])))
        throw InputError(located(file, truncatedProblem(0, w * h * static_cast<std::uint64_t>(channels) * (maxValue > 255 ? 2 : 1))));
    ++at; // the one whitespace byte before the texels
    const std::uint64_t bytesPerValue = maxValue > 255 ? 2 : 1;
    const std::uint64_t need = w * h * static_cast<std::uint64_t>(channels) * bytesPerValue;
    if (bytes.size() - at < need) throw InputError(located(file, truncatedProblem(bytes.size() - at, need)));
    TextureImage image;
    image.width = static_cast<int>(w);
    image.height = static_cast<int>(h);
    image.channels = channels;
    image.rgba.resize(w * h * 4);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + at);
    const auto value = [&](std::uint64_t i) -> std::uint8_t {
        const std::uint64_t v = bytesPerValue == 2 ? (std::uint64_t{data[2 * i]} << 8) | data[2 * i + 1] : data[i];
        return static_cast<std::uint8_t>((std::min(v, maxValue) * 255 + maxValue / 2) / maxValue);
    };
    for (std::uint64_t y = 0; y < h; ++y)
        for (std::uint64_t x = 0; x < w; ++x) {
            const std::uint64_t texel = y * w + x;
            std::uint8_t* out = &image.rgba[((h - 1 - y) * w + x) * 4]; // files start at the top row
            for (int c = 0; c < 3; ++c) out[c] = value(texel * static_cast<std::uint64_t>(channels) + static_cast<std::uint64_t>(channels == 1 ? 0 : c));
            out[3] = 255;
        }
    return image;
}

// An uncompressed TGA (colour-mapped, true-colour or grey: types 1 to 3) must hold the texels its
// header declares: stb_image 2.27 leaves the missing ones uninitialised; a run-length one (types 9
// to 11) at least the packets that could cover them. TGA has no magic number;
// this is stb's own test of its header, applied where no other format's magic is.
void checkUncompressedTga(std::string_view bytes, const std::string& file) {
    if (bytes.size() < 17 || encodedImageExtension(bytes) != "") return; // stb reads a header without its last byte
    for (const std::string_view magic : {std::string_view("BM"), std::string_view("GIF8"), std::string_view("8BPS"), std::string_view("#?")})
        if (bytes.substr(0, magic.size()) == magic) return;
    const auto byte = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[i])); };
    const auto le16 = [&](std::size_t i) { return byte(i) | (byte(i + 1) << 8); };
    const unsigned mapType = byte(1), type = byte(2), bits = byte(16);
    const bool runLength = type >= 9 && type <= 11;
    if (mapType > 1 || !((type >= 1 && type <= 3) || runLength) || (bits != 8 && bits != 15 && bits != 16 && bits != 24 && bits != 32))
        return;
    const std::uint64_t w = le16(12), h = le16(14);
    if (w == 0 || h == 0) return;
    const std::uint64_t mapBytes = mapType ? std::uint64_t{le16(5)} * ((byte(7) + 7) / 8) : 0;
    const std::uint64_t offset = 18 + byte(0) + mapBytes;
    const std::uint64_t texelBytes = (bits + 7) / 8;
    // Run-length packets (types 9 to 11) cover at most 128 texels each, with a header byte and
    // one texel: a 21-byte file declaring 16384 x 16384 would otherwise be decoded into 1 GiB.
    const std::uint64_t need = runLength ? (w * h + 127) / 128 * (1 + texelBytes) : w * h * texelBytes;
    const std::uint64_t have = bytes.size() > offset ? bytes.size() - offset : 0;
    if (have < need) throw InputError(located(file, truncatedProblem(have, need)));
}

} // namespace

namespace {

std::string sizeInMemory(std::uint64_t bytes) {
    return bytes >= kMiB ? std::to_string(bytes / kMiB) + " MiB" : std::to_string(bytes / 1024) + " KiB";
}

// An image of w x h texels past `maxDecodedBytes`: refused by its declared size.
void checkDecodedSize(std::uint64_t w, std::uint64_t h, std::uint64_t maxDecodedBytes, const std::string& file) {
    const std::uint64_t bytes = w * h * 4;
    if (bytes <= maxDecodedBytes) return;
    throw InputError(located(file, std::to_string(w) + "x" + std::to_string(h) + " texels (" + sizeInMemory(bytes) +
                                       " decoded): more than the " + sizeInMemory(maxDecodedBytes) +
                                       " of memory left to the texture images: not read"));
}

} // namespace

TextureImage decodeTextureImage(std::string_view bytes, const std::string& file, std::uint64_t maxDecodedBytes) {
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw InputError(located(file, "too large to decode"));
    if (std::optional<TextureImage> pnm = decodePnm(bytes, file)) {
        // Our own reader held its texels to the file's size; their count is checked here.
        checkDecodedSize(static_cast<std::uint64_t>(pnm->width), static_cast<std::uint64_t>(pnm->height), maxDecodedBytes, file);
        return std::move(*pnm);
    }
    checkUncompressedTga(bytes, file);
    const auto* begin = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(begin, length, &w, &h, &channels)) {
        if (const auto size = pngHeaderSize(bytes); size && (size->first > kMaxTextureSide || size->second > kMaxTextureSide))
            throw InputError(located(file, sizeProblem(size->first, size->second)));
        throw InputError(located(file, std::string("not a readable image: ") + stbi_failure_reason()));
    }
    const auto noTexels = [&] {
        return InputError(located(file, "not a readable image: its header declares " + std::to_string(w) + "x" + std::to_string(h) + " texels"));
    };
    if (w <= 0 || h <= 0) throw noTexels(); // a BMP of width -5, or 0: stb_image hands over no texels
    if (w > kMaxTextureSide || h > kMaxTextureSide)
        throw InputError(located(file, sizeProblem(static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h))));
    // No encoding stb reads packs more than about a thousand texels into a byte (deflate's limit
    // is 1032 bytes out per byte in; a run-length packet is 128 texels in 2 or more bytes), so a
    // large image declared by a small file is a header that lies, and stb would spend gigabytes
    // finding out (the fuzzer's 21-byte TGA declaring 16384 x 16384). Images of up to 4096 x 4096
    // are decoded whatever their size: the most they cost is 64 MiB.
    const std::uint64_t texels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    if (texels > kAlwaysDecodedTexels && texels > kTexelsPerByteAtMost * static_cast<std::uint64_t>(bytes.size()))
        throw InputError(located(file, "not a readable image: its header declares " + std::to_string(w) + "x" + std::to_string(h) +
                                           " texels, more than " + std::to_string(kTexelsPerByteAtMost) + " per byte of its " +
                                           std::to_string(bytes.size()) + " bytes: no encoding holds them"));
    checkDecodedSize(texels / static_cast<std::uint64_t>(h), static_cast<std::uint64_t>(h), maxDecodedBytes, file);
    checkPngDataFitsItsHeader(bytes, file);
    stbi_uc* data = stbi_load_from_memory(begin, length, &w, &h, &channels, 4);
    if (!data) throw InputError(located(file, std::string("not a readable image: ") + stbi_failure_reason()));
    if (w <= 0 || h <= 0) {
        stbi_image_free(data);
        throw noTexels();
    }
    TextureImage image;
    image.width = w;
    image.height = h;
    image.channels = channels;
    const std::size_t row = static_cast<std::size_t>(w) * 4;
    image.rgba.resize(row * static_cast<std::size_t>(h));
    // Files start at the top row; v = 0 is the bottom of the image.
    for (int y = 0; y < h; ++y)
        std::memcpy(&image.rgba[static_cast<std::size_t>(h - 1 - y) * row], data + static_cast<std::size_t>(y) * row, row);
    stbi_image_free(data);
    return image;
}

TextureImage loadTextureImage(const std::filesystem::path& path, std::uint64_t maxDecodedBytes) {
    // An image inside a glTF file (gltf.h) is read out of it.
    if (const auto embedded = gltfImageReference(path.string()))
        return decodeTextureImage(readGltfEmbeddedImage(*embedded), path.string(), maxDecodedBytes);
    return decodeTextureImage(readInputFile(path, InputKind::Texture), path.string(), maxDecodedBytes);
}

std::string encodePng(int width, int height, int channels, const std::uint8_t* topRowFirst) {
    std::string png;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(append, &png, width, height, channels, topRowFirst, width * channels)) png.clear();
    return png;
}

std::string withoutColourSpaceChunks(const std::string& png) {
    // Chunk by chunk after the 8-byte signature: 4 bytes of length, 4 of type, the data, 4 of
    // CRC (each chunk's CRC covers only itself, so the rest stay valid as they are).
    constexpr std::string_view kDropped[] = {"iCCP", "cHRM", "gAMA"};
    if (encodedImageExtension(png) != ".png") return png;
    std::string out = png.substr(0, 8);
    for (std::size_t at = 8; at < png.size();) {
        if (png.size() - at < 12) return png; // not whole chunks: left as it came
        const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[at + i])); };
        const std::uint32_t length = byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
        if (length > png.size() - at - 12) return png;
        const std::string_view type(png.data() + at + 4, 4);
        if (std::find(std::begin(kDropped), std::end(kDropped), type) == std::end(kDropped)) out.append(png, at, 12 + length);
        at += 12 + length;
    }
    return out;
}

WebImage webImage(const std::string& path) {
    const auto embedded = gltfImageReference(path);
    WebImage web;
    web.bytes = embedded ? readGltfEmbeddedImage(*embedded) : readInputFile(path, InputKind::Texture);
    const std::string signature = encodedImageExtension(web.bytes);
    if (!signature.empty()) {
        web.mimeType = signature == ".png" ? "image/png" : "image/jpeg";
        if (signature == ".png") web.bytes = withoutColourSpaceChunks(web.bytes);
        return web;
    }
    const TextureImage image = decodeTextureImage(web.bytes, path);
    // Our rows run from the bottom; a PNG's from the top.
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    std::vector<std::uint8_t> topFirst(image.rgba.size());
    for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y)
        std::memcpy(&topFirst[(static_cast<std::size_t>(image.height) - 1 - y) * row], &image.rgba[y * row], row);
    std::string png = encodePng(image.width, image.height, 4, topFirst.data());
    if (png.empty()) throw InputError(located(path, "cannot be encoded as PNG"));
    web.bytes = std::move(png);
    web.mimeType = "image/png";
    web.converted = true;
    return web;
}

std::shared_ptr<const TextureImage> TextureLibrary::get(const std::string& path) {
    auto it = entries_.find(path);
    if (it == entries_.end()) {
        Entry e;
        try {
            e.image = std::make_shared<const TextureImage>(loadTextureImage(path, maxBytes_ - std::min(maxBytes_, bytes_)));
            bytes_ += e.image->bytes();
        } catch (const InputError& error) {
            e.problem = error.what();
        }
        it = entries_.emplace(path, std::move(e)).first;
    }
    return it->second.image;
}

bool TextureLibrary::holdsNormalMap(const std::string& path) {
    if (!get(path)) return false;
    Entry& e = entries_.find(path)->second;
    if (e.normalMap < 0) e.normalMap = looksLikeNormalMap(*e.image) ? 1 : 0;
    return e.normalMap == 1;
}

std::string TextureLibrary::problem(const std::string& path) const {
    const auto it = entries_.find(path);
    return it == entries_.end() ? std::string() : it->second.problem;
}

void TextureLibrary::put(const std::string& path, TextureImage image) {
    Entry& e = entries_[path];
    if (e.image) bytes_ -= std::min<std::uint64_t>(bytes_, e.image->bytes());
    bytes_ += image.bytes();
    e = Entry{std::make_shared<const TextureImage>(std::move(image)), {}};
}

glm::vec3 sampleTexels(const TextureImage& image, const TextureMap& map, TexelRead read, glm::vec2 st, TextureFilter filter) {
    if (image.width <= 0 || image.height <= 0) return glm::vec3(1.0f);
    if (map.clamp) st = glm::clamp(st, 0.0f, 1.0f);
    const glm::vec2 size(static_cast<float>(image.width), static_cast<float>(image.height));
    if (filter == TextureFilter::Nearest) {
        const glm::vec2 p = glm::floor(st * size);
        return texelValue(image, texelIndex(static_cast<int>(p.x), image.width, map.clamp),
                          texelIndex(static_cast<int>(p.y), image.height, map.clamp), read, map.channel);
    }
    const glm::vec2 p = st * size - 0.5f;
    const glm::vec2 base = glm::floor(p), f = p - base;
    const int x0 = static_cast<int>(base.x), y0 = static_cast<int>(base.y);
    const auto at = [&](int dx, int dy) {
        return texelValue(image, texelIndex(x0 + dx, image.width, map.clamp), texelIndex(y0 + dy, image.height, map.clamp),
                          read, map.channel);
    };
    return glm::mix(glm::mix(at(0, 0), at(1, 0), f.x), glm::mix(at(0, 1), at(1, 1), f.x), f.y);
}

std::string_view mapFileLabel(std::string_view path) {
    const std::size_t fragment = path.rfind(kGltfImageFragment);
    const std::size_t slash = path.substr(0, fragment).find_last_of('/');
    return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

glm::vec2 mapCoordinates(const TextureMap& map, const TexCoordSets& uv) {
    const glm::vec2 scaled = uv.of(map) * map.scale;
    if (map.rotationDeg == 0.0f) return scaled + map.offset;
    const float c = std::cos(glm::radians(map.rotationDeg)), s = std::sin(glm::radians(map.rotationDeg));
    return glm::vec2(c * scaled.x - s * scaled.y, s * scaled.x + c * scaled.y) + map.offset;
}

glm::vec2 mapAxesRotation(const TextureMap& map) {
    if (map.rotationDeg == 0.0f) return {1.0f, 0.0f};
    return {std::cos(glm::radians(map.rotationDeg)), -std::sin(glm::radians(map.rotationDeg))};
}

glm::vec3 sampleMap(const TextureImage& image, const TextureMap& map, bool colour, const TexCoordSets& uv, TextureFilter filter) {
    if (image.width <= 0 || image.height <= 0) return glm::vec3(1.0f);
    const TexelRead read = !colour ? TexelRead::Scalar : map.channel == MapChannel::Default ? TexelRead::Colour : TexelRead::ColourChannel;
    return map.base + map.gain * sampleTexels(image, map, read, mapCoordinates(map, uv), filter);
}

float occlusionAt(const Material& material, const TexCoordSets& uv, TextureLibrary& textures, TextureFilter filter) {
    const std::optional<TextureMap>& map = material.maps[MapSlot::Occlusion];
    if (!map) return 1.0f;
    const auto image = textures.get(map->path);
    return image ? std::clamp(sampleMap(*image, *map, false, uv, filter).x, 0.0f, 1.0f) : 1.0f;
}

Material materialAt(const Material& material, const TexCoordSets& uv, TextureLibrary& textures, TextureFilter filter,
                    glm::vec3 vertexColour) {
    Material m = material;
    const auto sample = [&](MapSlot slot) -> std::optional<glm::vec3> {
        const std::optional<TextureMap>& map = material.maps[slot];
        if (!map) return std::nullopt;
        const auto image = textures.get(map->path);
        if (!image) return std::nullopt;
        return sampleMap(*image, *map, mapSlotInfo(slot).colour, uv, filter);
    };
    if (const auto v = sample(MapSlot::Ambient)) m.Oa *= *v;
    if (const auto v = sample(MapSlot::Diffuse)) m.Od *= *v;
    m.Oa *= vertexColour;
    m.Od *= vertexColour;
    if (const auto v = sample(MapSlot::Specular)) m.Os *= *v;
    if (const auto v = sample(MapSlot::Emission)) m.Ke *= *v;
    // map_Pr's roughness replaces n; then n map_Ns: a texel of 1 keeps n, 0 gives the least
    // shininess (kShininessMin).
    if (const auto v = sample(MapSlot::Roughness)) m.n = shininessFromRoughness(v->x);
    if (const auto v = sample(MapSlot::Shininess)) m.n = std::max(kShininessMin, m.n * v->x);
    // Last: the metal's specular colour is its base colour, map_Kd included.
    if (const auto v = sample(MapSlot::Metalness)) m = withMetalness(std::move(m), v->x);
    return m;
}

} // namespace phong

#include "phong/core/environment.h"

#include "phong/core/environment_sun.h"

#include "phong/core/input_file.h"
#include "phong/core/radiance_hdr.h"
#include "phong/core/texture_image.h"
#include "png_data.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>
#include <glm/common.hpp>
#include <limits>
#include <optional>
#include <glm/geometric.hpp>
#include <stb_image.h>
#include <stb_image_write.h>

namespace phong {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The one table of the background's names, in EnvironmentBackground's order: every other
// reading of them (the panel's list, the docs' "one of") is taken from it.
constexpr std::array<std::string_view, 3> kBackgroundNames{"color", "image", "blurred"};
constexpr std::array<std::string_view, 2> kBuiltinNames{"studio", "sky"};

int pow2AtLeast(float x) {
    int p = 1;
    while (static_cast<float>(p) < x && p < (1 << 20)) p *= 2;
    return p;
}

// The latitude of row y's top edge (row 0 at the top) in an image `height` rows high.
float rowTop(int y, int height) { return 0.5f * kPi - static_cast<float>(y) * kPi / static_cast<float>(height); }

// The lobe's width: max(R.w, 0)^n falls to e^-1/2 at about 1/sqrt(n + 1) radians from R.
float lobeWidth(float n) { return 1.0f / std::sqrt(n + 1.0f); }

// A texel of a built-in, by its direction: each is a sum of soft-edged emitters over a base.
using Painter = glm::vec3 (*)(glm::vec3 direction);

// Soft-edged rectangle in the (a, b) coordinates of a face: 1 inside, 0 outside, smooth within `edge`.
float panel(float a, float b, float halfA, float halfB, float edge) {
    const auto side = [&](float x, float half) { return std::clamp((half - std::abs(x)) / edge + 0.5f, 0.0f, 1.0f); };
    return side(a, halfA) * side(b, halfB);
}

glm::vec3 studio(glm::vec3 d) {
    // A grey room: lighter walls above the horizon, a darker floor; a large soft box overhead
    // (radiance 5), a strip light on each side (2.5) and a dim warm one behind the viewer.
    glm::vec3 c = d.y > 0.0f ? glm::vec3(0.15f, 0.15f, 0.16f) : glm::vec3(0.05f, 0.05f, 0.055f);
    if (d.y > 0.3f) c += glm::vec3(5.0f) * panel(d.x / d.y, d.z / d.y, 0.45f, 0.35f, 0.05f);
    if (std::abs(d.x) > 0.3f) {
        const float a = d.z / std::abs(d.x), b = d.y / std::abs(d.x);
        c += glm::vec3(2.5f) * panel(a, b - 0.25f, 0.12f, 0.6f, 0.04f);
    }
    if (d.z > 0.3f) c += glm::vec3(1.0f, 0.9f, 0.7f) * panel(d.x / d.z, d.y / d.z - 0.1f, 0.5f, 0.2f, 0.05f);
    return c;
}

glm::vec3 sky(glm::vec3 d) {
    // Zenith blue to a pale horizon, a brown-grey ground: a clear day without its sun.
    if (d.y >= 0.0f) {
        const float t = std::pow(d.y, 0.5f);
        return glm::mix(glm::vec3(1.1f, 1.15f, 1.2f), glm::vec3(0.25f, 0.45f, 0.9f), t);
    }
    return glm::mix(glm::vec3(0.35f, 0.32f, 0.28f), glm::vec3(0.12f, 0.11f, 0.1f), std::min(1.0f, -d.y * 3.0f));
}

EnvironmentImage painted(Painter paint, int width, int height) {
    EnvironmentImage image{width, height, std::vector<glm::vec3>(static_cast<std::size_t>(width) * static_cast<std::size_t>(height))};
    constexpr int kSub = 4; // 4 x 4 samples a texel: the emitters' edges are antialiased
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::vec3 sum(0.0f);
            for (int sy = 0; sy < kSub; ++sy)
                for (int sx = 0; sx < kSub; ++sx) {
                    const glm::vec2 uv((static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / kSub) / static_cast<float>(width),
                                       1.0f - (static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / kSub) / static_cast<float>(height));
                    sum += paint(equirectDirection(uv));
                }
            image.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = sum / float(kSub * kSub);
        }
    return image;
}

// Runs body(row) for rows [0, count) on every core.
template <typename Body>
void forEachRow(int count, Body body) {
    const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 16);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int row = t; row < count; row += threads) body(row);
        });
    for (std::thread& thread : pool) thread.join();
}

} // namespace

std::string_view toString(EnvironmentBackground b) {
    const auto i = static_cast<std::size_t>(b);
    return i < kBackgroundNames.size() ? kBackgroundNames[i] : "?";
}
std::optional<EnvironmentBackground> environmentBackgroundFromString(std::string_view s) {
    for (std::size_t i = 0; i < kBackgroundNames.size(); ++i)
        if (kBackgroundNames[i] == s) return static_cast<EnvironmentBackground>(i);
    return std::nullopt;
}
std::string environmentBackgroundNames() {
    std::string names;
    for (const std::string_view name : kBackgroundNames) names += (names.empty() ? "" : ", ") + std::string(name);
    return names;
}
std::span<const std::string_view> environmentBackgroundNameList() { return kBackgroundNames; }

std::span<const std::string_view> builtinEnvironmentNames() { return kBuiltinNames; }
bool isBuiltinEnvironment(std::string_view name) { return std::find(kBuiltinNames.begin(), kBuiltinNames.end(), name) != kBuiltinNames.end(); }

glm::vec3 EnvironmentImage::sample(glm::vec2 uv) const {
    const float fx = uv.x * static_cast<float>(width) - 0.5f, fy = (1.0f - uv.y) * static_cast<float>(height) - 0.5f;
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
    const auto wrapX = [&](int x) { return ((x % width) + width) % width; };
    const auto clampY = [&](int y) { return std::clamp(y, 0, height - 1); };
    const glm::vec3 top = glm::mix(at(wrapX(x0), clampY(y0)), at(wrapX(x0 + 1), clampY(y0)), tx);
    const glm::vec3 bottom = glm::mix(at(wrapX(x0), clampY(y0 + 1)), at(wrapX(x0 + 1), clampY(y0 + 1)), tx);
    return glm::mix(top, bottom, ty);
}

bool isEnvironmentImageFile(const std::filesystem::path& path) {
    const std::string extension = lowerExtension(path);
    return std::find(std::begin(kEnvironmentImageExtensions), std::end(kEnvironmentImageExtensions), extension) !=
           std::end(kEnvironmentImageExtensions);
}

glm::vec2 equirectUv(glm::vec3 d) {
    d = glm::normalize(d);
    return {std::atan2(d.z, d.x) / (2.0f * kPi) + 0.5f, std::asin(std::clamp(d.y, -1.0f, 1.0f)) / kPi + 0.5f};
}

glm::vec3 equirectDirection(glm::vec2 uv) {
    const float phi = (uv.x - 0.5f) * 2.0f * kPi, lat = (uv.y - 0.5f) * kPi;
    return {std::cos(lat) * std::cos(phi), std::sin(lat), std::cos(lat) * std::sin(phi)};
}

glm::mat3 unrotation(float rotationDeg) {
    const float a = rotationDeg * kPi / 180.0f, c = std::cos(a), s = std::sin(a);
    return {c, 0.0f, s, 0.0f, 1.0f, 0.0f, -s, 0.0f, c}; // columns: x' = x c - z s, z' = x s + z c
}

glm::vec3 unrotated(glm::vec3 d, float rotationDeg) { return unrotation(rotationDeg) * d; }

std::vector<float> rowSolidAngles(int width, int height) {
    std::vector<float> omega(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y)
        omega[static_cast<std::size_t>(y)] = 2.0f * kPi / static_cast<float>(width) * (std::sin(rowTop(y, height)) - std::sin(rowTop(y + 1, height)));
    return omega;
}

EnvironmentImage builtinEnvironment(std::string_view name) {
    if (name == "studio") return painted(studio, 256, 128);
    if (name == "sky") return painted(sky, 256, 128);
    throw InputError("environment \"" + std::string(name) + "\" is not a built-in one (studio, sky) nor a file");
}

EnvironmentImage decodeEnvironmentImage(std::string_view bytes, const std::string& file, Diagnostics* diagnostics) {
    if (isRadianceHdr(bytes)) {
        RadianceImage hdr = decodeRadianceHdr(bytes, file, kMaxEnvironmentWidth, kMaxEnvironmentHeight);
        if (hdr.width < 2) throw InputError(located(file, "1x" + std::to_string(hdr.height) + " texels: an environment is at least 2x1"));
        const bool black = std::all_of(hdr.texels.begin(), hdr.texels.end(), [](glm::vec3 c) { return c == glm::vec3(0.0f); });
        if (black && diagnostics) diagnostics->warn(located(file, "every texel is black: the environment adds no light"));
        return EnvironmentImage{hdr.width, hdr.height, std::move(hdr.texels)};
    }
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) throw InputError(located(file, "too large to decode"));
    const auto* begin = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(begin, length, &w, &h, &channels))
        throw InputError(located(file, std::string("not a readable environment image (.hdr, .png, .jpg): ") + stbi_failure_reason()));
    if (stbi_is_hdr_from_memory(begin, length)) // a Radiance file with a header our reader does not take
        throw InputError(located(file, "not a Radiance .hdr file this reader takes"));
    if (w > kMaxEnvironmentWidth || h > kMaxEnvironmentHeight || w < 2 || h < 1)
        throw InputError(located(file, std::to_string(w) + "x" + std::to_string(h) + " texels: an environment is 2x1 to " +
                                           std::to_string(kMaxEnvironmentWidth) + "x" + std::to_string(kMaxEnvironmentHeight)));
    // As for a texture (texture_image.cpp): a large panorama declared by a small file is a lying
    // header, refused before gigabytes are spent on it.
    const std::uint64_t texels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    if (texels > kAlwaysDecodedTexels && texels > kTexelsPerByteAtMost * static_cast<std::uint64_t>(bytes.size()))
        throw InputError(located(file, "not a readable environment image: its header declares " + std::to_string(w) + "x" +
                                           std::to_string(h) + " texels, more than " + std::to_string(kTexelsPerByteAtMost) +
                                           " per byte of its " + std::to_string(bytes.size()) + " bytes: no encoding holds them"));
    checkPngDataFitsItsHeader(bytes, file);
    stbi_uc* data = stbi_load_from_memory(begin, length, &w, &h, &channels, 3);
    if (!data) throw InputError(located(file, std::string("not a readable environment image: ") + stbi_failure_reason()));
    EnvironmentImage image{w, h, std::vector<glm::vec3>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h))};
    const std::size_t count = image.texels.size();
    // An 8-bit panorama holds sRGB values: decoded to the radiance they show (at most 1).
    std::array<float, 256> decode{};
    for (int v = 0; v < 256; ++v) {
        const float e = static_cast<float>(v) / 255.0f;
        decode[static_cast<std::size_t>(v)] = e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f);
    }
    for (std::size_t i = 0; i < count; ++i) image.texels[i] = {decode[data[3 * i]], decode[data[3 * i + 1]], decode[data[3 * i + 2]]};
    stbi_image_free(data);
    return image;
}

EnvironmentImage loadEnvironmentImage(const std::filesystem::path& path, Diagnostics* diagnostics) {
    return decodeEnvironmentImage(readInputFile(path, InputKind::Environment), path.string(), diagnostics);
}

std::string encodeHdr(const EnvironmentImage& image) {
    std::string bytes;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "texels are packed RGB floats");
    if (!stbi_write_hdr_to_func(append, &bytes, image.width, image.height, 3, &image.texels[0].x)) bytes.clear();
    return bytes;
}

EnvironmentImage environmentImage(const Environment& environment, Diagnostics* diagnostics) {
    EnvironmentImage image = isBuiltinEnvironment(environment.file) ? builtinEnvironment(environment.file)
                                                                    : loadEnvironmentImage(environment.file, diagnostics);
    if (environment.sun) {
        if (const std::optional<EnvironmentSun> sun = findSun(image)) return withoutSun(image, *sun);
        if (diagnostics) diagnostics->warn(located(environment.file, "has no sun to take out (environment.sun): drawn whole"));
    }
    return image;
}

EnvironmentImage downsampled(const EnvironmentImage& image, int times) {
    EnvironmentImage current = image;
    for (int t = 0; t < times && current.width >= 2 && current.height >= 2; ++t) {
        const std::vector<float> omega = rowSolidAngles(current.width, current.height);
        EnvironmentImage half{current.width / 2, current.height / 2, {}};
        half.texels.resize(static_cast<std::size_t>(half.width) * static_cast<std::size_t>(half.height));
        for (int y = 0; y < half.height; ++y) {
            const float a = omega[static_cast<std::size_t>(2 * y)], b = omega[static_cast<std::size_t>(2 * y + 1)];
            for (int x = 0; x < half.width; ++x)
                half.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(half.width) + static_cast<std::size_t>(x)] =
                    (a * (current.at(2 * x, 2 * y) + current.at(2 * x + 1, 2 * y)) + b * (current.at(2 * x, 2 * y + 1) + current.at(2 * x + 1, 2 * y + 1))) /
                    (2.0f * (a + b));
        }
        current = std::move(half);
    }
    return current;
}

glm::vec3 lobeIntegral(const EnvironmentImage& image, glm::vec3 R, float n, const glm::vec3* clipAbove, float* weights, float perLobe,
                       bool bilinear) {
    R = glm::normalize(R);
    const int W = image.width, H = image.height;
    const float texelAngle = kPi / static_cast<float>(H);
    // Where the lobe is above e^-9 of its peak (n (1 - cos rho) = 9): what lies past it adds
    // less than 1e-4 of the integral.
    const float rho = n > 4.5f ? std::acos(1.0f - 9.0f / n) : kPi;
    const float latR = std::asin(std::clamp(R.y, -1.0f, 1.0f)), phiR = std::atan2(R.z, R.x);
    const int yFirst = std::clamp(static_cast<int>(std::floor((0.5f * kPi - (latR + rho)) / texelAngle)), 0, H - 1);
    const int yLast = std::clamp(static_cast<int>(std::floor((0.5f * kPi - (latR - rho)) / texelAngle)), 0, H - 1);
    const bool aroundPole = latR + rho >= 0.5f * kPi || latR - rho <= -0.5f * kPi || rho >= 0.5f * kPi;
    const float halfPhi = aroundPole ? kPi : std::asin(std::min(1.0f, std::sin(rho) / std::cos(latR)));
    const float texelU = 2.0f * kPi / static_cast<float>(W);
    const int columns = aroundPole ? W : std::min(W, 2 * static_cast<int>(std::ceil(halfPhi / texelU)) + 2);
    const int xFirst = aroundPole ? 0 : static_cast<int>(std::floor((phiR - halfPhi + kPi) / texelU));
    // Sub-texels at most 1 / perLobe of the lobe's width apart, at most 8 x 8 a texel.
    const int sub = std::clamp(static_cast<int>(std::ceil(texelAngle * perLobe / lobeWidth(n))), 1, 8);
    // The window's columns' directions, once: the loops below are a dot product and a power.
    const int samplesAcross = columns * sub;
    std::array<float, 2 * 8 * 4096> trig; // cos, sin of each sub-column's longitude (columns <= W <= 16384 / 4 at sub > 1)
    std::vector<float> wideTrig;
    float* cosSin = trig.data();
    if (static_cast<std::size_t>(2 * samplesAcross) > trig.size()) {
        wideTrig.resize(static_cast<std::size_t>(2 * samplesAcross));
        cosSin = wideTrig.data();
    }
    for (int j = 0; j < samplesAcross; ++j) {
        const float phi = (static_cast<float>(xFirst) + (static_cast<float>(j) + 0.5f) / static_cast<float>(sub)) * texelU - kPi;
        cosSin[2 * j] = std::cos(phi);
        cosSin[2 * j + 1] = std::sin(phi);
    }
    const float cutoff = std::cos(rho); // past it the lobe adds nothing we keep
    // The chain's n are powers of 2: c^n by squaring, a few multiplications where powf was a
    // quarter of the prefilter's time. (Its rounding, about n ulp, is what powf's answer to the
    // already rounded c carries anyway.)
    const float log2n = std::round(std::log2(std::max(n, 1.0f)));
    const int squarings = n >= 1.0f && n <= 65536.0f && std::exp2(log2n) == n ? static_cast<int>(log2n) : -1;
    const auto power = [&](float c) {
        if (squarings < 0) return std::pow(c, n);
        for (int k = 0; k < squarings; ++k) c *= c;
        return c;
    };
    glm::vec3 sum(0.0f);
    float weightSum = 0.0f;
    for (int y = yFirst; y <= yLast; ++y) {
        for (int sy = 0; sy < sub; ++sy) {
            const float top = rowTop(y, H) - texelAngle * static_cast<float>(sy) / static_cast<float>(sub);
            const float bottom = top - texelAngle / static_cast<float>(sub);
            const float lat = 0.5f * (top + bottom), cosLat = std::cos(lat), sinLat = std::sin(lat);
            const float omega = texelU / static_cast<float>(sub) * (std::sin(top) - std::sin(bottom));
            const float a = R.x * cosLat, b = R.y * sinLat, c = R.z * cosLat;
            for (int i = 0; i < columns; ++i) {
                const int x = ((xFirst + i) % W + W) % W;
                float w = 0.0f;
                for (int sx = 0; sx < sub; ++sx) {
                    const float* cs = &cosSin[2 * (i * sub + sx)];
                    const float cosine = a * cs[0] + b + c * cs[1];
                    if (cosine <= cutoff || cosine <= 0.0f) continue;
                    if (clipAbove && clipAbove->x * cosLat * cs[0] + clipAbove->y * sinLat + clipAbove->z * cosLat * cs[1] <= 0.0f) continue;
                    const float lobe = power(cosine);
                    if (bilinear) {
                        const glm::vec2 uv((static_cast<float>(xFirst) + (static_cast<float>(i * sub + sx) + 0.5f) / static_cast<float>(sub)) /
                                               static_cast<float>(W),
                                           lat / kPi + 0.5f);
                        sum += image.sample(uv) * (lobe * omega);
                        weightSum += lobe * omega;
                    } else {
                        w += lobe;
                    }
                }
                if (w > 0.0f) sum += image.at(x, y) * (w * omega), weightSum += w * omega;
            }
        }
    }
    if (weights) *weights = weightSum;
    return sum;
}

float lobeShareAbove(float elevation, float n) {
    // R in the x-y plane at `elevation` above the surface z = 0... as (cos e, 0, sin e) with the
    // surface's normal +z; the lobe integrated over the sphere on a fine latitude-longitude grid.
    const glm::vec3 R(std::cos(elevation), 0.0f, std::sin(elevation));
    const int rows = 128, columns = 256; // the ratio of two sums on one grid: its error mostly cancels
    // The table's n are powers of 2: c^n by squaring (as lobeIntegral does), not pow.
    const double log2n = std::round(std::log2(std::max(static_cast<double>(n), 1.0)));
    const int squarings = std::exp2(log2n) == static_cast<double>(n) && log2n <= 16.0 ? static_cast<int>(log2n) : -1;
    double above = 0.0, all = 0.0;
    for (int y = 0; y < rows; ++y) {
        const float theta = kPi * (static_cast<float>(y) + 0.5f) / static_cast<float>(rows); // from +z
        const float omega = std::sin(theta);
        for (int x = 0; x < columns; ++x) {
            const float phi = 2.0f * kPi * (static_cast<float>(x) + 0.5f) / static_cast<float>(columns);
            const glm::vec3 w(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            const float c = glm::dot(R, w);
            if (c <= 0.0f) continue;
            double power = c;
            if (squarings < 0) power = std::pow(power, static_cast<double>(n));
            else
                for (int k = 0; k < squarings; ++k) power *= power;
            const double lobe = power * omega;
            all += lobe;
            if (w.z > 0.0f) above += lobe;
        }
    }
    return all > 0.0 ? static_cast<float>(above / all) : 0.5f;
}

std::vector<float> horizonTable(int elevations) {
    std::vector<float> table(static_cast<std::size_t>(elevations) * kEnvironmentLevels);
    forEachRow(kEnvironmentLevels, [&](int k) {
        for (int i = 0; i < elevations; ++i) {
            const float e = -0.5f * kPi + kPi * static_cast<float>(i) / static_cast<float>(elevations - 1);
            table[static_cast<std::size_t>(k * elevations + i)] = lobeShareAbove(e, std::exp2(static_cast<float>(k)));
        }
    });
    return table;
}

glm::vec3 halfVectorIntegral(const EnvironmentImage& image, glm::vec3 N, glm::vec3 V, float n) {
    const int W = image.width, H = image.height;
    const float texelAngle = kPi / static_cast<float>(H), texelU = 2.0f * kPi / static_cast<float>(W);
    // (N.H)^n is about as wide in w as a Phong lobe of n / 4.
    const int sub = std::clamp(static_cast<int>(std::ceil(texelAngle / (lobeWidth(n * 0.25f) / 3.0f))), 1, 8);
    glm::vec3 sum(0.0f);
    for (int y = 0; y < H; ++y)
        for (int sy = 0; sy < sub; ++sy) {
            const float top = rowTop(y, H) - texelAngle * static_cast<float>(sy) / static_cast<float>(sub);
            const float bottom = top - texelAngle / static_cast<float>(sub);
            const float lat = 0.5f * (top + bottom), cosLat = std::cos(lat), sinLat = std::sin(lat);
            const float omega = texelU / static_cast<float>(sub) * (std::sin(top) - std::sin(bottom));
            for (int x = 0; x < W; ++x) {
                float w = 0.0f;
                for (int sx = 0; sx < sub; ++sx) {
                    const float phi = (static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / static_cast<float>(sub)) * texelU - kPi;
                    const glm::vec3 dir(cosLat * std::cos(phi), sinLat, cosLat * std::sin(phi));
                    const glm::vec3 half = dir + V;
                    if (glm::dot(N, dir) <= 0.0f || glm::dot(half, half) < 1e-12f) continue;
                    const float c = glm::dot(N, glm::normalize(half));
                    if (c > 0.0f) w += std::pow(c, n);
                }
                if (w > 0.0f) sum += image.at(x, y) * (w * omega);
            }
        }
    return sum;
}

EnvironmentLobes environmentLobes(const EnvironmentImage& image) {
    EnvironmentLobes lobes;
    int levels = 0;
    while ((image.width >> levels) > 2048) ++levels;
    lobes.background = downsampled(image, levels);
    for (int k = 0; k < kEnvironmentLevels; ++k) {
        const float n = std::exp2(static_cast<float>(k)), width = lobeWidth(n);
        // Texels about the lobe's width apart in the level and in its source (or the image's own,
        // where that is coarser: lobeIntegral then splits its texels).
        const int outWidth = std::clamp(pow2AtLeast(2.0f * kPi / width), 64, 512);
        // The source at least 2 texels a lobe's width (64 wide for n <= 16, which cost the most:
        // their lobes cover the sphere), and never under 128 for the narrower ones.
        const int sourceFloor = std::clamp(pow2AtLeast(4.0f * kPi / width), 64, 128);
        int halvings = 0;
        while ((image.width >> (halvings + 1)) >= std::max(sourceFloor, pow2AtLeast(2.0f * kPi / width)) && (image.height >> (halvings + 1)) >= 1) ++halvings;
        const EnvironmentImage source = downsampled(image, halvings);
        // No finer than the source: a lobe narrower than its texels shows them, bilinearly.
        const int levelWidth = std::min(outWidth, std::max(64, source.width));
        EnvironmentImage& level = lobes.levels[static_cast<std::size_t>(k)];
        level = {levelWidth, levelWidth / 2, std::vector<glm::vec3>(static_cast<std::size_t>(levelWidth) * static_cast<std::size_t>(levelWidth / 2))};
        forEachRow(level.height, [&](int y) {
            for (int x = 0; x < level.width; ++x) {
                const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(level.width),
                                   1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(level.height));
                // The lobe-weighted mean, divided by the quadrature's own lobe integral so that
                // its error cancels: a uniform image gives its radiance exactly.
                float weights = 0.0f;
                // A sample a lobe's width apart: the division by the weights takes the rest.
                const glm::vec3 integral = lobeIntegral(source, equirectDirection(uv), n, nullptr, &weights, 1.0f, false);
                level.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x)] =
                    weights > 0.0f ? integral / weights : glm::vec3(0.0f);
            }
        });
    }
    return lobes;
}

glm::vec3 lobeMean(const EnvironmentLobes& lobes, glm::vec3 R, float n) {
    const float level = std::clamp(std::log2(std::max(n, 1.0f)), 0.0f, static_cast<float>(kEnvironmentLevels - 1));
    const int below = std::min(static_cast<int>(level), kEnvironmentLevels - 2);
    const glm::vec2 uv = equirectUv(R);
    return glm::mix(lobes.levels[static_cast<std::size_t>(below)].sample(uv), lobes.levels[static_cast<std::size_t>(below + 1)].sample(uv),
                    level - static_cast<float>(below));
}

} // namespace phong

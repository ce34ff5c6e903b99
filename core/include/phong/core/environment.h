#pragma once
// Light from an image of the world: an equirectangular panorama (three.js's convention, +Y up)
// read as the limit of many directional lights. Each direction w adds what a directional light
// from w with ld = ls = L(w) dw adds under the scene's shading, energy normalisation and Fatt
// rule, so the diffuse sum gains E(N) = integral L(w) max(N.w, 0) dw and the specular sum
// P(R, n) = integral L(w) max(R.w, 0)^n dw (docs/file-formats.md, Environment).
//
// The renderer reads P from a chain of prefiltered images, one per n = 4^level (environmentLobes);
// the CPU reference integrates it directly (environmentSums), with the horizon clip w.N > 0 that
// the chain leaves out.
#include "phong/core/diagnostics.h"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phong {

enum class EnvironmentBackground {
    Color,   // the scene's background colour, as without an environment
    Image,   // the panorama itself behind the model
    Blurred, // the panorama as the n = 64 lobe sees it
};
std::string_view toString(EnvironmentBackground);
std::optional<EnvironmentBackground> environmentBackgroundFromString(std::string_view);
std::string environmentBackgroundNames();
std::span<const std::string_view> environmentBackgroundNameList();

// The scene's environment: `file` empty is none (what every file before version 4 means).
struct Environment {
    std::string file;           // a built-in's name (builtinEnvironmentNames) or an image file
    float intensity = 1.0f;     // times every texel
    float rotationDeg = 0.0f;   // about +Y, counter-clockwise seen from above
    EnvironmentBackground background = EnvironmentBackground::Color;
    // Its sun taken out (environment_sun.h): the brightest compact region drawn as its surround,
    // a directional light carrying its light instead.
    bool sun = false;

    bool on() const { return !file.empty(); }
    bool operator==(const Environment&) const = default;
};

// Panoramas that need no file: "studio" (a grey room under a large soft box and two strip
// lights, as three.js's RoomEnvironment) and "sky" (a clear sky over a dark ground, no sun).
std::span<const std::string_view> builtinEnvironmentNames();
bool isBuiltinEnvironment(std::string_view name);

// The file extensions an environment can be read from.
inline constexpr std::string_view kEnvironmentImageExtensions[] = {".hdr", ".png", ".jpg", ".jpeg"};
bool isEnvironmentImageFile(const std::filesystem::path& path); // by its extension, any case
inline constexpr int kMaxEnvironmentWidth = 16384, kMaxEnvironmentHeight = 8192;

// Linear radiance, row 0 at the top (straight up), column 0 at u = 0.
struct EnvironmentImage {
    int width = 0, height = 0;
    std::vector<glm::vec3> texels;

    const glm::vec3& at(int x, int y) const { return texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
    // Bilinear, wrapping across u and clamped at the poles: the GPU's GL_REPEAT / GL_CLAMP_TO_EDGE.
    glm::vec3 sample(glm::vec2 uv) const;
};

// Three.js's equirectangular mapping: direction (x, y, z) is at u = atan2(z, x) / 2pi + 0.5 across
// and v = asin(y) / pi + 0.5 up (v = 1, the top row, straight up).
glm::vec2 equirectUv(glm::vec3 direction);
glm::vec3 equirectDirection(glm::vec2 uv);
// The world direction `direction` is seen along in the image once the environment is turned
// by `rotationDeg` about +Y.
glm::vec3 unrotated(glm::vec3 direction, float rotationDeg);
// The same as a matrix, for the shaders' uniforms.
glm::mat3 unrotation(float rotationDeg);

// A built-in's image, made here (InputError for a name that is not one).
EnvironmentImage builtinEnvironment(std::string_view name);
// A Radiance .hdr (RGBE, read by radiance_hdr.h) as it is, or a PNG or JPEG decoded from sRGB,
// through readInputFile; at most 16384 x 8192. An all-black .hdr is read with a warning.
// InputError naming the file and the problem.
EnvironmentImage loadEnvironmentImage(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr);
EnvironmentImage decodeEnvironmentImage(std::string_view bytes, const std::string& file, Diagnostics* diagnostics = nullptr);
// The image as a Radiance .hdr file's bytes (RGBE, run-length encoded).
std::string encodeHdr(const EnvironmentImage& image);
// Each texel's solid angle, by row (every texel of a row has the same), in an image of that size.
std::vector<float> rowSolidAngles(int width, int height);
// The environment's image: a built-in's, else the file's.
EnvironmentImage environmentImage(const Environment& environment, Diagnostics* diagnostics = nullptr);

// The image halved in each direction `times` times, each texel the solid-angle weighted mean of
// the four it covers: the energy stays where it was.
EnvironmentImage downsampled(const EnvironmentImage& image, int times);

// integral L(w) max(R.w, 0)^n dw over the image (R in the image's frame), with w.N > 0 required
// as well when `clipAbove` is given (a light below the surface adds nothing). Exact quadrature
// over the texels near the lobe, each split into sub-texels as the lobe needs.
// `weights`, where given, receives the quadrature's own integral of the lobe alone (2pi / (n + 1)
// to the quadrature's accuracy): dividing by it makes a uniform image exact.
// `perLobe` is how many samples span the lobe's width (1 / sqrt(n + 1) radians) at least;
// `bilinear` reads the radiance between texel centres as the GPU does (else each texel is flat).
glm::vec3 lobeIntegral(const EnvironmentImage& image, glm::vec3 R, float n, const glm::vec3* clipAbove = nullptr,
                       float* weights = nullptr, float perLobe = 2.0f, bool bilinear = true);

// The share of a lobe max(R.w, 0)^n that lies above a surface R is at `elevation` radians over
// (1 at +pi/2, (1 + sin e) / 2 for n = 1, 0 at -pi/2): what the horizon takes from a uniform
// environment's highlight. Numerical, for the table below.
float lobeShareAbove(float elevation, float n);
// lobeShareAbove for `elevations` elevations evenly from -pi/2 to pi/2 (ends included), for each
// level of the chain in turn: the shaders' horizon table.
std::vector<float> horizonTable(int elevations);
// integral L(w) max(N.H, 0)^n dw over w.N > 0, H the half vector of w and V: Blinn-Phong's
// lobe, which is not symmetric about any axis. Quadrature over the whole image.
glm::vec3 halfVectorIntegral(const EnvironmentImage& image, glm::vec3 N, glm::vec3 V, float n);

// The prefiltered chain: level k is A_k(R) = (n_k + 1) / 2pi * integral L(w) max(R.w, 0)^n_k dw
// for n_k = 2^k (a lobe-weighted mean radiance: for a uniform L it is L at every level), each at
// the resolution its lobe needs. P(R, n) = 2pi / (n + 1) * A(R, n), A interpolated in log2 n
// (a factor of 4 between levels interpolated 3 % wrong between them on the studio; 2 keeps it under 1 %).
inline constexpr int kEnvironmentLevels = 13; // n = 1, 2, 4, ..., 4096
struct EnvironmentLobes {
    std::array<EnvironmentImage, kEnvironmentLevels> levels;
    // The image's own texels at a size for the background (at most 2048 wide).
    EnvironmentImage background;
};
EnvironmentLobes environmentLobes(const EnvironmentImage& image);
// A(R, n) read from the chain as the shaders read it (bilinear in each level, linear in log2 n
// between levels, the last level beyond n = 4096).
glm::vec3 lobeMean(const EnvironmentLobes& lobes, glm::vec3 R, float n);

} // namespace phong

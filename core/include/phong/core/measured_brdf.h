#pragma once
// Measured BRDFs as the MERL database holds them (Matusik et al. 2003): a table of 90 x 90 x 180
// RGB values over Rusinkiewicz's half/difference angles (theta_h, theta_d, phi_d), theta_h
// indexed by its square root so the highlight gets the most bins. Two sources fill a table: a
// MERL `.binary` file (the database's own format), or one of the 100 small networks of the
// Neural-BRDF project that follow the measurements (data/measured/, SOURCES.md there), tabulated
// once so the renderer and the reference evaluate both kinds the same way.
#include "phong/core/diagnostics.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace phong {

inline constexpr int kMerlThetaHBins = 90, kMerlThetaDBins = 90, kMerlPhiDBins = 180;
inline constexpr std::size_t kMerlBins = std::size_t(kMerlThetaHBins) * kMerlThetaDBins * kMerlPhiDBins; // 1,458,000
// MERL's scale from the stored numbers to the BRDF in 1/sr, per channel.
inline constexpr std::array<double, 3> kMerlScale = {1.0 / 1500.0, 1.15 / 1500.0, 1.66 / 1500.0};

// Rusinkiewicz's coordinates of a pair of directions (radians): the half vector's polar angle,
// and the incoming direction's polar and azimuthal angles in the frame where the half vector is
// the pole. phi_d in [0, pi) (a BRDF is the same at phi_d + pi, by reciprocity).
struct HalfDiffAngles {
    double thetaH = 0.0, thetaD = 0.0, phiD = 0.0;
};
// For unit directions `in` (towards the light) and `out` (towards the viewer) in the surface's
// frame (z the normal).
HalfDiffAngles halfDiffAngles(glm::dvec3 in, glm::dvec3 out);

// The bin MERL's reader (BRDFRead.cpp) looks a pair of directions up in: theta_h's index is
// floor(sqrt(theta_h / (pi/2)) 90), theta_d's floor(theta_d / (pi/2) 90), phi_d's
// floor(phi_d / pi 180), each clamped into its range.
struct MerlBin {
    int thetaH = 0, thetaD = 0, phiD = 0;
    std::size_t index() const { return (std::size_t(thetaH) * kMerlThetaDBins + std::size_t(thetaD)) * kMerlPhiDBins + std::size_t(phiD); }
};
MerlBin merlBin(const HalfDiffAngles& angles);
// The angles at the middle of a bin (theta_h's middle in its square-root scale): where
// tabulating a network samples it, and what merlBin maps back to the same bin.
HalfDiffAngles merlBinCentre(const MerlBin& bin);

// A filled table: the BRDF (1/sr, linear RGB) per bin.
class MerlTable {
public:
    MerlTable() : rgb_(kMerlBins) {}
    glm::vec3& at(const MerlBin& bin) { return rgb_[bin.index()]; }
    const glm::vec3& at(const MerlBin& bin) const { return rgb_[bin.index()]; }
    // The value for two unit directions in the surface's frame; 0 below the surface.
    glm::vec3 lookup(glm::dvec3 in, glm::dvec3 out) const;
    // The value for unit light direction L and viewer direction V about the unit normal N, in any
    // frame: the steps the renderer's measuredBrdf (shaders/lighting.glsl) takes, in float, so
    // the reference and the GPU pick the same bin. 0 where L or V is below the surface.
    glm::vec3 lookup(glm::vec3 N, glm::vec3 L, glm::vec3 V) const;
    const std::vector<glm::vec3>& values() const { return rgb_; }
    std::vector<glm::vec3>& values() { return rgb_; } // by MerlBin::index()

private:
    std::vector<glm::vec3> rgb_;
};

// The directional albedo of a table seen from `thetaOutDeg` off the normal: the integral of
// f(wi, wo) cos theta_i over the incoming hemisphere, per channel. Integrated over the half
// vector (dwi = 4 (wo.h) dwh), theta_h in 256 steps of its square root (the table's own spacing,
// so a sharp highlight gets samples) and phi_h in 128. What a measured material reflects of a
// uniform ambient light, and what the Material panel's energy line says of it.
glm::vec3 directionalAlbedo(const MerlTable& table, double thetaOutDeg);

// A MERL `.binary` file: three int32 (90, 90, 180), then 3 x 1,458,000 doubles (every red value,
// then green, then blue), scaled by kMerlScale; negative values (bins the gonioreflectometer never
// saw) read as 0. InputError naming the file and what is wrong with its header or size.
MerlTable readMerlBinary(const std::filesystem::path& path);
MerlTable parseMerlBinary(std::string_view bytes, const std::string& file);

// One Neural-BRDF network, 6 -> 21 -> 21 -> 3 (SOURCES.md): x = (sin theta_h, 0, cos theta_h,
// d), d the difference vector; a1 = relu(x W1 + b1), a2 = relu(a1 W2 + b2),
// y = max(exp(a2 W3 + b3) - 1, 0): the BRDF in 1/sr.
struct NeuralBrdf {
    std::array<float, 6 * 21> w1{};
    std::array<float, 21> b1{};
    std::array<float, 21 * 21> w2{};
    std::array<float, 21> b2{};
    std::array<float, 21 * 3> w3{};
    std::array<float, 3> b3{};

    glm::vec3 evaluate(const HalfDiffAngles& angles) const;
};

// The networks of a `nbrdf-weights` file by material name. InputError naming the file and the
// key of what is missing or of the wrong shape.
std::map<std::string, NeuralBrdf, std::less<>> loadNeuralBrdfs(const std::filesystem::path& path);
std::map<std::string, NeuralBrdf, std::less<>> parseNeuralBrdfs(std::string_view text, const std::string& file);

// The network sampled at every bin's centre: the table a measured material is drawn from.
MerlTable tabulate(const NeuralBrdf& network);

} // namespace phong

// MERL tables, their `.binary` files and the Neural-BRDF networks (measured_brdf.h).
#include "phong/core/measured_brdf.h"

#include "phong/core/input_file.h"
#include "phong/core/json_place.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

namespace phong {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

// `v` turned by `angle` about the unit `axis` (Rodrigues' formula).
glm::dvec3 rotated(glm::dvec3 v, glm::dvec3 axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

int clampIndex(double value, int bins) { return std::clamp(static_cast<int>(value), 0, bins - 1); }

} // namespace

HalfDiffAngles halfDiffAngles(glm::dvec3 in, glm::dvec3 out) {
    const glm::dvec3 half = glm::normalize(in + out);
    HalfDiffAngles a;
    a.thetaH = std::acos(std::clamp(half.z, -1.0, 1.0));
    const double phiH = std::atan2(half.y, half.x);
    // The incoming direction in the frame where the half vector is the pole.
    const glm::dvec3 diff = rotated(rotated(in, {0.0, 0.0, 1.0}, -phiH), {0.0, 1.0, 0.0}, -a.thetaH);
    a.thetaD = std::acos(std::clamp(diff.z, -1.0, 1.0));
    a.phiD = std::atan2(diff.y, diff.x);
    if (a.phiD < 0.0) a.phiD += std::numbers::pi;
    if (a.phiD >= std::numbers::pi) a.phiD -= std::numbers::pi;
    return a;
}

MerlBin merlBin(const HalfDiffAngles& a) {
    MerlBin bin;
    bin.thetaH = a.thetaH <= 0.0 ? 0 : clampIndex(std::sqrt(a.thetaH / kHalfPi) * kMerlThetaHBins, kMerlThetaHBins);
    bin.thetaD = clampIndex(a.thetaD / kHalfPi * kMerlThetaDBins, kMerlThetaDBins);
    double phi = a.phiD;
    if (phi < 0.0) phi += std::numbers::pi;
    bin.phiD = clampIndex(phi / std::numbers::pi * kMerlPhiDBins, kMerlPhiDBins);
    return bin;
}

HalfDiffAngles merlBinCentre(const MerlBin& bin) {
    const double h = (bin.thetaH + 0.5) / kMerlThetaHBins;
    return {h * h * kHalfPi, (bin.thetaD + 0.5) / kMerlThetaDBins * kHalfPi, (bin.phiD + 0.5) / kMerlPhiDBins * std::numbers::pi};
}

glm::vec3 MerlTable::lookup(glm::dvec3 in, glm::dvec3 out) const {
    if (in.z <= 0.0 || out.z <= 0.0) return glm::vec3(0.0f);
    return at(merlBin(halfDiffAngles(in, out)));
}

glm::vec3 MerlTable::lookup(glm::vec3 N, glm::vec3 L, glm::vec3 V) const {
    if (glm::dot(N, L) <= 0.0f || glm::dot(N, V) <= 0.0f) return glm::vec3(0.0f);
    constexpr float kHalfPiF = 1.57079632679f;
    const glm::vec3 H = glm::normalize(L + V);
    const float cosH = std::clamp(glm::dot(N, H), -1.0f, 1.0f);
    const glm::vec3 across = H - N * cosH;
    const float acrossLength = glm::length(across);
    // The frame's x axis: the half vector's direction across the surface (any, when H is N).
    const glm::vec3 T = acrossLength > 1e-6f
                            ? across / acrossLength
                            : glm::normalize(glm::cross(N, std::abs(N.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 B = glm::cross(N, T);
    const glm::vec3 l(glm::dot(L, T), glm::dot(L, B), glm::dot(L, N));
    const float sinH = std::sqrt(std::max(1.0f - cosH * cosH, 0.0f));
    const glm::vec3 d(l.x * cosH - l.z * sinH, l.y, l.x * sinH + l.z * cosH); // L turned by -theta_h about B
    const float thetaH = std::acos(cosH);
    const float thetaD = std::acos(std::clamp(d.z, -1.0f, 1.0f));
    float phiD = std::atan2(d.y, d.x);
    if (phiD < 0.0f) phiD += 2.0f * kHalfPiF;
    MerlBin bin;
    bin.thetaH = std::clamp(static_cast<int>(std::sqrt(thetaH / kHalfPiF) * 90.0f), 0, kMerlThetaHBins - 1);
    bin.thetaD = std::clamp(static_cast<int>(thetaD / kHalfPiF * 90.0f), 0, kMerlThetaDBins - 1);
    bin.phiD = std::clamp(static_cast<int>(phiD / (2.0f * kHalfPiF) * 180.0f), 0, kMerlPhiDBins - 1);
    return at(bin);
}

glm::vec3 directionalAlbedo(const MerlTable& table, double thetaOutDeg) {
    constexpr int kThetaSteps = 256, kPhiSteps = 128;
    const double t = thetaOutDeg * std::numbers::pi / 180.0;
    const glm::dvec3 out(std::sin(t), 0.0, std::cos(t));
    glm::dvec3 sum(0.0);
    for (int i = 0; i < kThetaSteps; ++i) {
        // theta_h = u^2 pi/2, so dtheta_h = pi u du.
        const double u = (i + 0.5) / kThetaSteps, thetaH = u * u * kHalfPi, dTheta = std::numbers::pi * u / kThetaSteps;
        for (int j = 0; j < kPhiSteps; ++j) {
            const double phiH = (j + 0.5) / kPhiSteps * 2.0 * std::numbers::pi;
            const glm::dvec3 half(std::sin(thetaH) * std::cos(phiH), std::sin(thetaH) * std::sin(phiH), std::cos(thetaH));
            const double outDotHalf = glm::dot(out, half);
            if (outDotHalf <= 0.0) continue;
            const glm::dvec3 in = 2.0 * outDotHalf * half - out;
            if (in.z <= 0.0) continue;
            const double measure = 4.0 * outDotHalf * std::sin(thetaH) * dTheta * (2.0 * std::numbers::pi / kPhiSteps);
            sum += glm::dvec3(table.lookup(in, out)) * (in.z * measure);
        }
    }
    return glm::vec3(sum);
}

MerlTable parseMerlBinary(std::string_view bytes, const std::string& file) {
    constexpr std::size_t kHeader = 3 * sizeof(std::int32_t), kExpected = kHeader + 3 * kMerlBins * sizeof(double);
    if (bytes.size() < kHeader) throw InputError(located(file, "shorter than a MERL header (3 int32: 90, 90, 180)"));
    std::int32_t dims[3];
    std::memcpy(dims, bytes.data(), kHeader);
    if (dims[0] != kMerlThetaHBins || dims[1] != kMerlThetaDBins || dims[2] != kMerlPhiDBins)
        throw InputError(located(file, "a MERL header says 90 90 180; this one says " + std::to_string(dims[0]) + " " +
                                           std::to_string(dims[1]) + " " + std::to_string(dims[2])));
    if (bytes.size() != kExpected)
        throw InputError(located(file, std::to_string(bytes.size()) + " bytes: a MERL file of 90 x 90 x 180 bins holds " +
                                           std::to_string(kExpected)));
    MerlTable table;
    std::vector<glm::vec3>& rgb = table.values();
    for (std::size_t channel = 0; channel < 3; ++channel) {
        const char* data = bytes.data() + kHeader + channel * kMerlBins * sizeof(double);
        for (std::size_t i = 0; i < kMerlBins; ++i) {
            double v;
            std::memcpy(&v, data + i * sizeof(double), sizeof v);
            // Bins the instrument never measured hold negative numbers: no light.
            rgb[i][static_cast<int>(channel)] = std::isfinite(v) && v > 0.0 ? static_cast<float>(v * kMerlScale[channel]) : 0.0f;
        }
    }
    return table;
}

MerlTable readMerlBinary(const std::filesystem::path& path) {
    return parseMerlBinary(readInputFile(path, InputKind::MeasuredBrdf), path.string());
}

glm::vec3 NeuralBrdf::evaluate(const HalfDiffAngles& a) const {
    const float x[6] = {static_cast<float>(std::sin(a.thetaH)), 0.0f, static_cast<float>(std::cos(a.thetaH)),
                        static_cast<float>(std::sin(a.thetaD) * std::cos(a.phiD)),
                        static_cast<float>(std::sin(a.thetaD) * std::sin(a.phiD)), static_cast<float>(std::cos(a.thetaD))};
    float a1[21], a2[21];
    for (int j = 0; j < 21; ++j) {
        float s = b1[static_cast<std::size_t>(j)];
        for (int i = 0; i < 6; ++i) s += x[i] * w1[static_cast<std::size_t>(i * 21 + j)];
        a1[j] = std::max(s, 0.0f);
    }
    for (int j = 0; j < 21; ++j) {
        float s = b2[static_cast<std::size_t>(j)];
        for (int i = 0; i < 21; ++i) s += a1[i] * w2[static_cast<std::size_t>(i * 21 + j)];
        a2[j] = std::max(s, 0.0f);
    }
    glm::vec3 y;
    for (int j = 0; j < 3; ++j) {
        float s = b3[static_cast<std::size_t>(j)];
        for (int i = 0; i < 21; ++i) s += a2[i] * w3[static_cast<std::size_t>(i * 3 + j)];
        y[j] = std::max(std::exp(s) - 1.0f, 0.0f);
    }
    return y;
}

namespace {

// A weight matrix of `rows` x `cols` (each row one input) or a bias vector (rows 0), row-major.
template <std::size_t N>
void readWeights(const nlohmann::json& material, const char* key, std::size_t rows, std::size_t cols, std::array<float, N>& into,
                 const std::string& where) {
    const auto it = material.find(key);
    const std::string at = where + "." + key;
    if (it == material.end() || !it->is_array()) throw InputError(at + ": missing or not an array");
    const auto number = [&](const nlohmann::json& v) {
        if (!v.is_number()) throw InputError(at + ": holds something that is not a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) throw InputError(at + ": holds a number that is not finite");
        return static_cast<float>(d);
    };
    if (rows == 0) {
        if (it->size() != cols) throw InputError(at + ": expected " + std::to_string(cols) + " numbers, found " + std::to_string(it->size()));
        for (std::size_t j = 0; j < cols; ++j) into[j] = number((*it)[j]);
        return;
    }
    if (it->size() != rows) throw InputError(at + ": expected " + std::to_string(rows) + " rows, found " + std::to_string(it->size()));
    for (std::size_t i = 0; i < rows; ++i) {
        const nlohmann::json& row = (*it)[i];
        if (!row.is_array() || row.size() != cols)
            throw InputError(at + "[" + std::to_string(i) + "]: expected " + std::to_string(cols) + " numbers");
        for (std::size_t j = 0; j < cols; ++j) into[i * cols + j] = number(row[j]);
    }
}

} // namespace

std::map<std::string, NeuralBrdf, std::less<>> parseNeuralBrdfs(std::string_view text, const std::string& file) {
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) throw InputError(located(file, "not a JSON object"));
    if (doc.value("format", std::string()) != "nbrdf-weights")
        throw InputError(located(file, "its \"format\" is not \"nbrdf-weights\""));
    const auto materials = doc.find("materials");
    if (materials == doc.end() || !materials->is_object()) throw InputError(located(file, "has no \"materials\" object"));
    std::map<std::string, NeuralBrdf, std::less<>> out;
    try {
        for (const auto& [name, m] : materials->items()) {
            const std::string where = "materials." + name;
            if (!m.is_object()) throw InputError(where + ": not an object");
            NeuralBrdf n;
            readWeights(m, "W1", 6, 21, n.w1, where);
            readWeights(m, "b1", 0, 21, n.b1, where);
            readWeights(m, "W2", 21, 21, n.w2, where);
            readWeights(m, "b2", 0, 21, n.b2, where);
            readWeights(m, "W3", 21, 3, n.w3, where);
            readWeights(m, "b3", 0, 3, n.b3, where);
            out.emplace(name, n);
        }
    } catch (const InputError& e) {
        throw InputError(located(file, e.what()));
    }
    return out;
}

std::map<std::string, NeuralBrdf, std::less<>> loadNeuralBrdfs(const std::filesystem::path& path) {
    return parseNeuralBrdfs(readInputFile(path, InputKind::JsonText), path.string());
}

MerlTable tabulate(const NeuralBrdf& network) {
    MerlTable table;
    for (int h = 0; h < kMerlThetaHBins; ++h)
        for (int d = 0; d < kMerlThetaDBins; ++d)
            for (int p = 0; p < kMerlPhiDBins; ++p) {
                const MerlBin bin{h, d, p};
                table.at(bin) = network.evaluate(merlBinCentre(bin));
            }
    return table;
}

} // namespace phong

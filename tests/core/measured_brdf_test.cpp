// Measured BRDFs: MERL's half/difference angles and bins, the `.binary` reader on files made at
// test time (and refusing wrong ones), the shipped Neural-BRDF networks against their documented
// check value, and the tabulation a measured material is drawn from.
#include "support/input_error.h"
#include "support/test_paths.h"

#include "phong/core/measured_brdf.h"
#include "phong/core/measured_library.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <random>
#include <sys/stat.h>

using namespace phong;
using phong::test::inputErrorOf;
using phong::test::TempDir;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

glm::dvec3 direction(double thetaDeg, double phiDeg) {
    const double t = thetaDeg * kDeg, p = phiDeg * kDeg;
    return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

const std::map<std::string, NeuralBrdf, std::less<>>& shipped() {
    static const auto networks = loadNeuralBrdfs(phong::test::projectData() / "measured/merl-nbrdf.json");
    return networks;
}

} // namespace

TEST(MeasuredBrdf, HalfDifferenceAnglesOfKnownPairs) {
    // A mirror pair: the half vector is the normal, the difference is the incoming direction.
    HalfDiffAngles a = halfDiffAngles(direction(30, 0), direction(30, 180));
    EXPECT_NEAR(a.thetaH, 0.0, 1e-9);
    EXPECT_NEAR(a.thetaD, 30 * kDeg, 1e-9);
    // Both along the normal: everything 0.
    a = halfDiffAngles(direction(0, 0), direction(0, 0));
    EXPECT_NEAR(a.thetaH, 0.0, 1e-9);
    EXPECT_NEAR(a.thetaD, 0.0, 1e-9);
    // The same direction twice at 40 degrees: the half vector is it, no difference angle.
    a = halfDiffAngles(direction(40, 70), direction(40, 70));
    EXPECT_NEAR(a.thetaH, 40 * kDeg, 1e-9);
    EXPECT_NEAR(a.thetaD, 0.0, 1e-7);
    // In the plane of incidence, 20 and 60 degrees either side of the normal: the half vector is 20
    // degrees from the normal towards the viewer's side, each direction 40 degrees from it, and
    // the difference lies in that plane (phi_d 0 or 180, which reciprocity folds to 0).
    a = halfDiffAngles(direction(20, 180), direction(60, 0));
    EXPECT_NEAR(a.thetaH, 20 * kDeg, 1e-9);
    EXPECT_NEAR(a.thetaD, 40 * kDeg, 1e-9);
    EXPECT_NEAR(std::min(a.phiD, std::numbers::pi - a.phiD), 0.0, 1e-7);
}

TEST(MeasuredBrdf, EveryBinsCentreFallsInItsOwnBinAndThetaHIsIndexedByItsSquareRoot) {
    for (int h = 0; h < kMerlThetaHBins; ++h)
        for (int d = 0; d < kMerlThetaDBins; ++d)
            for (int p = 0; p < kMerlPhiDBins; p += 7) {
                const MerlBin bin{h, d, p};
                const MerlBin back = merlBin(merlBinCentre(bin));
                ASSERT_EQ(back.index(), bin.index()) << h << " " << d << " " << p;
            }
    // MERL's square-root indexing: half of theta_h's bins lie within 22.5 degrees (a quarter of
    // the range) of the normal.
    EXPECT_EQ(merlBin({22.4 * kDeg, 0.0, 0.0}).thetaH, 44);
    EXPECT_EQ(merlBin({22.6 * kDeg, 0.0, 0.0}).thetaH, 45);
    EXPECT_EQ(merlBin({89.99 * kDeg, 89.99 * kDeg, 179.99 * kDeg}).index(), kMerlBins - 1);
}

TEST(MeasuredBrdf, TheBinaryReaderReadsAFileMadeHereAndRefusesWrongOnes) {
    TempDir dir;
    // Every bin's red value its index, green twice that, blue a constant; one bin unmeasured (-1).
    const auto write = [&](const std::string& name, std::int32_t h, std::size_t doubles) {
        std::ofstream out(dir / name, std::ios::binary);
        const std::int32_t dims[3] = {h, 90, 180};
        out.write(reinterpret_cast<const char*>(dims), sizeof dims);
        for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t i = 0; i < doubles / 3; ++i) {
                double v = c == 0 ? double(i) : c == 1 ? 2.0 * double(i) : 3.0;
                if (i == 1234) v = -1.0;
                out.write(reinterpret_cast<const char*>(&v), sizeof v);
            }
    };
    write("made.binary", 90, 3 * kMerlBins);
    const MerlTable table = readMerlBinary(dir / "made.binary");
    const MerlBin bin{12, 34, 56};
    EXPECT_FLOAT_EQ(table.at(bin).r, static_cast<float>(double(bin.index()) / 1500.0));
    EXPECT_FLOAT_EQ(table.at(bin).g, static_cast<float>(2.0 * double(bin.index()) * 1.15 / 1500.0));
    EXPECT_FLOAT_EQ(table.at(bin).b, static_cast<float>(3.0 * 1.66 / 1500.0));
    EXPECT_EQ(table.values()[1234], glm::vec3(0.0f)) << "an unmeasured bin is no light";
    // lookup() finds the bin MERL's reader would.
    const glm::dvec3 in = direction(35, 10), out = direction(50, 200);
    EXPECT_EQ(table.lookup(in, out), table.at(merlBin(halfDiffAngles(in, out))));
    EXPECT_EQ(table.lookup(direction(95, 0), out), glm::vec3(0.0f)) << "below the surface";

    const std::string file = (dir / "wrong.binary").string();
    write("wrong.binary", 64, 3 * kMerlBins);
    EXPECT_EQ(inputErrorOf([&] { readMerlBinary(file); }), file + ": a MERL header says 90 90 180; this one says 64 90 180");
    write("wrong.binary", 90, 3 * 1000);
    EXPECT_EQ(inputErrorOf([&] { readMerlBinary(file); }),
              file + ": 24012 bytes: a MERL file of 90 x 90 x 180 bins holds 34992012");
    std::ofstream(file, std::ios::binary | std::ios::trunc) << "abc";
    EXPECT_EQ(inputErrorOf([&] { readMerlBinary(file); }), file + ": shorter than a MERL header (3 int32: 90, 90, 180)");
    ASSERT_EQ(::mkfifo((dir / "pipe.binary").c_str(), 0600), 0);
    EXPECT_NE(inputErrorOf([&] { readMerlBinary(dir / "pipe.binary"); }).find("not a regular file (a FIFO)"), std::string::npos);
}

TEST(MeasuredBrdf, TheShippedNetworksGiveTheirDocumentedCheckValue) {
    ASSERT_EQ(shipped().size(), 100u);
    const NeuralBrdf& paint = shipped().at("blue-metallic-paint");
    const glm::vec3 y = paint.evaluate({15 * kDeg, 30 * kDeg, 90 * kDeg});
    EXPECT_NEAR(y.r, 0.03547f, 5e-5f);
    EXPECT_NEAR(y.g, 0.03028f, 5e-5f);
    EXPECT_NEAR(y.b, 0.07861f, 5e-5f);
}

TEST(MeasuredBrdf, BrokenNetworkFilesAreRefusedByKey) {
    const auto refused = [](const std::string& text) { return inputErrorOf([&] { parseNeuralBrdfs(text, "n.json"); }); };
    EXPECT_EQ(refused("[]"), "n.json: not a JSON object");
    EXPECT_EQ(refused(R"({"format": "x", "materials": {}})"), "n.json: its \"format\" is not \"nbrdf-weights\"");
    EXPECT_EQ(refused(R"({"format": "nbrdf-weights", "materials": {"a": {"W1": [[1]]}}})"), "n.json: materials.a.W1: expected 6 rows, found 1");
    EXPECT_EQ(refused(R"({"format": "nbrdf-weights", "materials": {"a": {}}})"), "n.json: materials.a.W1: missing or not an array");
}

TEST(MeasuredBrdf, ATabulatedNetworkHoldsItsValueAtEveryBinsCentre) {
    const NeuralBrdf& paint = shipped().at("blue-metallic-paint");
    const MerlTable table = tabulate(paint);
    for (const MerlBin bin : {MerlBin{0, 0, 0}, MerlBin{12, 40, 90}, MerlBin{89, 89, 179}, MerlBin{45, 10, 3}})
        EXPECT_EQ(table.at(bin), paint.evaluate(merlBinCentre(bin))) << bin.thetaH << " " << bin.thetaD << " " << bin.phiD;
    // Looked up through directions, the table is the network at the bin's centre: close to the
    // network at the directions themselves where the BRDF varies slowly (the check value's place).
    const HalfDiffAngles check{15 * kDeg, 30 * kDeg, 90 * kDeg};
    const glm::vec3 viaTable = table.at(merlBin(check));
    EXPECT_NEAR(viaTable.b, 0.07861f, 0.004f);
}

TEST(MeasuredBrdf, TheRenderersLookupFindsMerlsBinInAnyFrame) {
    // Each bin holds its own index, so a lookup says which bin it read.
    MerlTable table;
    for (std::size_t i = 0; i < kMerlBins; ++i) table.values()[i] = glm::vec3(static_cast<float>(i));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto hemisphere = [&] {
        const double z = 0.02 + 0.98 * unit(random), phi = 2.0 * std::numbers::pi * unit(random), r = std::sqrt(1.0 - z * z);
        return glm::dvec3(r * std::cos(phi), r * std::sin(phi), z);
    };
    // A frame turned away from the surface's own: the normal, and the directions with it.
    const glm::dvec3 N = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
    const glm::dvec3 T = glm::normalize(glm::cross(N, glm::dvec3(1, 0, 0))), B = glm::cross(N, T);
    const auto turned = [&](glm::dvec3 v) { return glm::vec3(T * v.x + B * v.y + N * v.z); };
    int differing = 0;
    constexpr int kPairs = 20000;
    for (int i = 0; i < kPairs; ++i) {
        const glm::dvec3 in = hemisphere(), out = hemisphere();
        const float merl = static_cast<float>(merlBin(halfDiffAngles(in, out)).index());
        EXPECT_EQ(table.lookup(in, out).x, merl);
        if (table.lookup(glm::vec3(N), turned(in), turned(out)).x != merl) ++differing;
    }
    // Float against double, at a bin's edge: a few pairs in a thousand may fall in the next bin.
    EXPECT_LT(differing, kPairs / 200) << differing << " of " << kPairs;
    // Below the surface: nothing.
    EXPECT_EQ(table.lookup(glm::vec3(0, 0, 1), glm::vec3(0, 0.6f, -0.8f), glm::vec3(0, 0, 1)), glm::vec3(0.0f));
}

TEST(MeasuredBrdf, TheDirectionalAlbedoOfALambertianTableIsItsAlbedo) {
    // f = rho / pi everywhere reflects rho of the light from any direction (to 0.2 %: the
    // integration's steps), and a table of zeros nothing.
    MerlTable table;
    for (glm::vec3& v : table.values()) v = glm::vec3(0.2f, 0.5f, 0.8f) / static_cast<float>(std::numbers::pi);
    for (const double theta : {0.0, 30.0, 60.0}) {
        const glm::vec3 albedo = directionalAlbedo(table, theta);
        EXPECT_NEAR(albedo.r, 0.2f, 0.0004f) << theta;
        EXPECT_NEAR(albedo.g, 0.5f, 0.001f) << theta;
        EXPECT_NEAR(albedo.b, 0.8f, 0.0016f) << theta;
    }
    EXPECT_EQ(directionalAlbedo(MerlTable(), 0.0), glm::vec3(0.0f));
    // A measured material's ambient colour is that albedo, split into ka and Oa.
    const Material m = measuredMaterial(Material{}, "lambert", table);
    EXPECT_EQ(m.measured, "lambert");
    EXPECT_NEAR(m.ka, 0.8f, 0.002f);
    EXPECT_NEAR(m.Oa.r, 0.25f, 0.002f);
}

// Fitting Phong's lobes to measured BRDFs: Ngan's error integrated against a closed form, a made-up
// material sampled into a table and fitted back, determinism, the published Ngan fits' reader, and
// a real material's fit against the published one.
#include "support/input_error.h"
#include "support/test_paths.h"

#include "phong/core/lobe.h"
#include "phong/core/measured_fit.h"
#include "phong/core/measured_library.h"
#include "phong/core/measured_presets.h"
#include "phong/core/ngan_fits.h"
#include "phong/core/preset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace phong;
using phong::test::inputErrorOf;

namespace {

constexpr double kPi = std::numbers::pi;

const std::vector<BrdfSample>& samples() {
    static const std::vector<BrdfSample> domain = brdfErrorSamples();
    return domain;
}

MerlTable constantTable(float value) {
    MerlTable t;
    for (glm::vec3& v : t.values()) v = glm::vec3(value);
    return t;
}

// A Blinn-Phong BRDF written into every bin at its centre, as a measurement of it would read.
MerlTable blinnPhongTable(glm::dvec3 diffuse, glm::dvec3 specular, double n) {
    MerlTable t;
    const double scale = (n + 8.0) / (8.0 * kPi);
    for (int h = 0; h < kMerlThetaHBins; ++h) {
        const double lobe = scale * std::pow(std::cos(merlBinCentre({h, 0, 0}).thetaH), n);
        for (int d = 0; d < kMerlThetaDBins; ++d)
            for (int p = 0; p < kMerlPhiDBins; ++p) t.at({h, d, p}) = glm::vec3(diffuse / kPi + specular * lobe);
    }
    return t;
}

} // namespace

TEST(MeasuredFit, TheErrorOfAConstantDifferenceIsItsClosedForm) {
    // (f_m - f) = c everywhere: E^2 = 3 c^2 (integral of cos^2 theta_i dwi) (integral of dwo), both
    // over the 80-degree cap: 2 pi (1 - cos^3 80) / 3 and 2 pi (1 - cos 80).
    const double cos80 = std::cos(80.0 * kPi / 180.0);
    const double exact = std::sqrt(3.0 * 0.25 * (2.0 * kPi * (1.0 - cos80 * cos80 * cos80) / 3.0) * (2.0 * kPi * (1.0 - cos80)));
    const double integrated = brdfError(constantTable(0.5f), samples(), LobeBrdf{});
    EXPECT_NEAR(integrated / exact, 1.0, 0.003) << integrated << " against " << exact;
    // The same difference made by the model rather than the table: a Lambertian of albedo pi c.
    const double lambertian = brdfError(constantTable(0.0f), samples(), LobeBrdf{glm::dvec3(0.5 * kPi), {}, 1.0, 0.0, false});
    EXPECT_NEAR(lambertian / exact, 1.0, 0.003);
    // And a table equal to its model has no error at all.
    EXPECT_NEAR(brdfError(constantTable(0.25f), samples(), LobeBrdf{glm::dvec3(0.25 * kPi), {}, 1.0, 0.0, false}), 0.0, 1e-6);
}

TEST(MeasuredFit, TheDomainHoldsOnlyPairsWithin80DegreesAndItsHighlightBinsAreNarrow) {
    ASSERT_FALSE(samples().empty());
    EXPECT_LT(samples().size(), kMerlBins);
    for (const BrdfSample& s : samples()) {
        ASSERT_GT(s.weight, 0.0);
        ASSERT_LE(s.NdotH, 1.0);
        ASSERT_LE(s.RdotV, 1.0 + 1e-12);
    }
    // theta_h's first bin is 0.011 degrees wide: a lobe of n = 121,000 (0.17 degrees) spans bins.
    EXPECT_GT(samples().front().NdotH, std::cos(0.011 * kPi / 180.0));
}

TEST(MeasuredFit, AMadeUpBlinnPhongMaterialComesBackWithin1PercentInEveryParameter) {
    struct Case {
        glm::dvec3 diffuse, specular;
        double n;
    };
    for (const Case& c : {Case{{0.5, 0.2, 0.1}, {0.3, 0.3, 0.4}, 80.0}, Case{{0.05, 0.08, 0.3}, {0.6, 0.5, 0.4}, 15000.0},
                          Case{{0.7, 0.7, 0.7}, {0.04, 0.05, 0.06}, 4.0}}) {
        const MeasuredFit fit = fitMeasured(blinnPhongTable(c.diffuse, c.specular, c.n), samples(), ShadingModel::BlinnPhong);
        EXPECT_NEAR(fit.brdf.n / c.n, 1.0, 0.01) << c.n;
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(fit.brdf.diffuse[i] / c.diffuse[i], 1.0, 0.01) << c.n << " diffuse " << i;
            EXPECT_NEAR(fit.brdf.specular[i] / c.specular[i], 1.0, 0.01) << c.n << " specular " << i;
        }
        EXPECT_TRUE(fit.brdf.halfVector);
        // The material says the same: kd Od and ks Os are the albedos, n the exponent.
        EXPECT_NEAR(fit.material.kd * fit.material.Od.r, fit.brdf.diffuse.r, 1e-6);
        EXPECT_NEAR(fit.material.ks * fit.material.Os.b, fit.brdf.specular.b, 1e-6);
        EXPECT_NEAR(fit.material.n, fit.brdf.n, 1e-3 * fit.brdf.n);
        EXPECT_LT(fit.error, 1e-3 * brdfError(blinnPhongTable(c.diffuse, c.specular, c.n), samples(), LobeBrdf{}));
    }
}

TEST(MeasuredFit, FittingIsDeterministicAndThePhongFitOfABlinnPhongTableIsWorse) {
    const MerlTable table = blinnPhongTable({0.3, 0.2, 0.1}, {0.5, 0.5, 0.5}, 300.0);
    const MeasuredFit a = fitMeasured(table, samples(), ShadingModel::BlinnPhong);
    const MeasuredFit b = fitMeasured(table, samples(), ShadingModel::BlinnPhong);
    EXPECT_EQ(a.material, b.material);
    EXPECT_EQ(a.error, b.error);
    const MeasuredFit phong = fitMeasured(table, samples(), ShadingModel::Phong);
    EXPECT_FALSE(phong.brdf.halfVector);
    EXPECT_GT(phong.error, 10.0 * a.error);
}

TEST(NganFits, TheListIsReadAndBrokenLinesAreRefusedByLine) {
    const auto fits = parseNganFits("# a comment\n\nred = Aggregate(Lambertian(albedo = [0.1, 0.2, 0.3]), "
                                    "NganBlinnPhong(albedo = [0.01, 0.02, 0.03], sharpness = 120.5))\r\n",
                                    "n.fit");
    ASSERT_EQ(fits.size(), 1u);
    const NganFit& red = fits.at("red");
    EXPECT_EQ(red.diffuseAlbedo, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(red.specularAlbedo, glm::dvec3(0.01, 0.02, 0.03));
    EXPECT_EQ(red.sharpness, 120.5);
    EXPECT_NEAR(red.brdf(true).scale, 122.5 / (2.0 * kPi), 1e-12);

    const auto refused = [](const std::string& text) { return inputErrorOf([&] { parseNganFits(text, "n.fit"); }); };
    EXPECT_EQ(refused("\nred Aggregate"), "n.fit:2: expected NAME = Aggregate(...)");
    EXPECT_EQ(refused("red = Aggregate(Lambertian(albedo = [0.1, x, 0.3]))"), "n.fit:1: expected a number at column 43");
    EXPECT_EQ(refused("red = Aggregate(Lambertian(albedo = [0.1, 0.2, 0.3]))"), "n.fit:1: expected \"NganBlinnPhong(\"");
    const std::string line = "a = Aggregate(Lambertian(albedo = [0, 0, 0]), NganBlinnPhong(albedo = [0, 0, 0], sharpness = 2))\n";
    EXPECT_EQ(refused(line + line), "n.fit:2: \"a\" is listed twice");
    EXPECT_EQ(refused("a = Aggregate(Lambertian(albedo = [0, 0, 0]), NganBlinnPhong(albedo = [0, 0, 0], sharpness = 0))"),
              "n.fit:1: the sharpness must be above 0");
}

TEST(NganFits, OurBlinnPhongFitOfBlueMetallicPaintIsAtLeastAsGoodAsThePublishedOne) {
    const auto fitsFile = phong::test::sharedMeasured() / "ngan_blinnphong.fit";
    if (!std::filesystem::exists(fitsFile)) GTEST_SKIP() << fitsFile << " is not here";
    const auto published = loadNganFits(fitsFile);
    EXPECT_EQ(published.size(), 86u);
    const auto networks = loadNeuralBrdfs(phong::test::projectData() / "measured/merl-nbrdf.json");
    const MerlTable paint = tabulate(networks.at("blue-metallic-paint"));
    const NganFit& ngan = published.at("blue-metallic-paint");
    const MeasuredFit ours = fitMeasured(paint, samples(), ShadingModel::BlinnPhong);
    const double theirs = std::min(brdfError(paint, samples(), ngan.brdf(true)), brdfError(paint, samples(), ngan.brdf(false)));
    EXPECT_LE(ours.error, theirs);
    EXPECT_GT(ours.error, 0.0);
}

// --- the preset library fitted to the shipped materials (measured_presets.h) ---

TEST(MeasuredPresets, TheLibraryHoldsAPhongAndABlinnPhongFitOfEachShippedMaterial) {
    const std::vector<MeasuredPreset>& presets = shippedMeasuredPresets();
    ASSERT_EQ(presets.size(), 2 * shippedMeasuredNames().size());
    for (std::size_t i = 0; i < presets.size(); i += 2) {
        const MeasuredPreset& phongFit = presets[i]; // by source, then in ShadingModel's order
        const MeasuredPreset& blinn = presets[i + 1];
        EXPECT_EQ(blinn.source, shippedMeasuredNames()[i / 2]);
        EXPECT_EQ(phongFit.source, blinn.source);
        EXPECT_EQ(blinn.shading, ShadingModel::BlinnPhong) << blinn.source;
        EXPECT_EQ(phongFit.shading, ShadingModel::Phong) << blinn.source;
        EXPECT_GT(blinn.error, 0.0) << blinn.source;
        EXPECT_EQ(blinn.material.name, blinn.source + " (Blinn-Phong fit)");
        EXPECT_TRUE(blinn.material.measured.empty());
    }
}

TEST(MeasuredPresets, ShippedPresetsAreWhatTheFitGivesToday) {
    MeasuredLibrary library;
    for (const std::string source : {"blue-metallic-paint", "gold-metallic-paint"}) {
        const std::shared_ptr<const MerlTable> table = library.table(source);
        for (const ShadingModel shading : {ShadingModel::BlinnPhong, ShadingModel::Phong}) {
            const auto shipped = std::find_if(shippedMeasuredPresets().begin(), shippedMeasuredPresets().end(),
                                              [&](const MeasuredPreset& p) { return p.source == source && p.shading == shading; });
            ASSERT_NE(shipped, shippedMeasuredPresets().end()) << source;
            const MeasuredFit fit = fitMeasured(*table, samples(), shading, shipped->material.name);
            EXPECT_EQ(fit.material, shipped->material) << source << " " << toString(shading);
            EXPECT_NEAR(fit.error / shipped->error, 1.0, 1e-9) << source << " " << toString(shading);
        }
    }
}

TEST(MeasuredPresets, AFittedPresetReadsBackAndABrokenFitIsRefusedByKey) {
    MeasuredPreset p{Material{}, "paint.binary", ShadingModel::Phong, 0.25, 0.5};
    p.material.name = "Paint (Phong fit)";
    const JsonContext context{"p.json", {}, nullptr};
    const std::optional<MeasuredPreset> back = measuredPresetFromJson(toJson(p), Place(context, ""));
    ASSERT_TRUE(back);
    EXPECT_EQ(back->material, p.material);
    EXPECT_EQ(back->source, "paint.binary");
    EXPECT_EQ(back->shading, ShadingModel::Phong);
    EXPECT_EQ(back->error, 0.25);
    EXPECT_EQ(back->nganError, 0.5);
    // A plain preset is no fitted one; a fit without its error, or fitted with Gouraud, is refused.
    EXPECT_FALSE(measuredPresetFromJson(presetToJson(p.material), Place(context, "")));
    Json broken = toJson(p);
    broken["measured_fit"].erase("error");
    EXPECT_EQ(inputErrorOf([&] { measuredPresetFromJson(broken, Place(context, "")); }), "p.json: measured_fit: has no \"error\"");
    broken = toJson(p);
    broken["measured_fit"]["shading"] = "gouraud";
    EXPECT_EQ(inputErrorOf([&] { measuredPresetFromJson(broken, Place(context, "")); }),
              "p.json: measured_fit.shading: \"gouraud\": expected phong or blinn-phong");
    // Applying one turns on what it was fitted with, and says so.
    Scene scene;
    EXPECT_EQ(applyFittedLook(scene, p), "energy normalisation on");
    EXPECT_TRUE(scene.normalizeEnergy);
    EXPECT_EQ(applyFittedLook(scene, p), "");
}

TEST(MeasuredViews, TheLobeAndTheImageSliceOfATableAgreeWithTheLobesThatMadeIt) {
    // A Blinn-Phong table: its slice is the lobes' own at every cell's bin, and its lobe in the
    // plane of incidence peaks at the mirror angle, as the analytic lobe does.
    const glm::dvec3 diffuse(0.3, 0.2, 0.1), specular(0.5, 0.5, 0.5);
    const MerlTable table = blinnPhongTable(diffuse, specular, 60.0);
    const LobeBrdf lobes = LobeBrdf::normalised(diffuse, specular, 60.0, ShadingModel::BlinnPhong);
    const BrdfSlice slice = brdfSlice(table, lobes, 45);
    ASSERT_EQ(slice.measured.size(), 45u * 45u);
    double worst = 0.0;
    for (std::size_t i = 0; i < slice.measured.size(); ++i)
        if (slice.fitted[i].r > 0.0f) worst = std::max(worst, std::abs(double(slice.measured[i].r) / slice.fitted[i].r - 1.0));
    EXPECT_LT(worst, 0.1) << "a bin's centre against the cell's own angles";
    EXPECT_GT(slice.measured[0].r, 10.0f * slice.measured[44].r); // theta_h 0 (left) is the highlight
    const std::vector<LobeSample> lobe = sampleLobe(table, 30.0f);
    ASSERT_EQ(lobe.size(), 181u);
    const auto peak = std::max_element(lobe.begin(), lobe.end(), [](const LobeSample& a, const LobeSample& b) { return a.intensity.r < b.intensity.r; });
    EXPECT_NEAR(peak->thetaDeg, 30, 1);
    EXPECT_EQ(lobe.front().intensity, glm::vec3(0.0f)); // -90: along the surface

    // The cells' angles: a table holding each bin's own indices is read at theta_h across,
    // theta_d down and phi_d 90 degrees.
    MerlTable indices;
    for (int h = 0; h < kMerlThetaHBins; ++h)
        for (int d = 0; d < kMerlThetaDBins; ++d)
            for (int p = 0; p < kMerlPhiDBins; ++p) indices.at({h, d, p}) = glm::vec3(float(h), float(d), float(p));
    const BrdfSlice cells = brdfSlice(indices, lobes, 45);
    for (const auto& [row, column] : {std::pair{10, 20}, {30, 5}, {44, 10}}) {
        const HalfDiffAngles at{(column + 0.5) / 45.0 * kPi / 2.0, (row + 0.5) / 45.0 * kPi / 2.0, kPi / 2.0};
        const MerlBin bin = merlBin(at);
        const glm::vec3 read = cells.measured[static_cast<std::size_t>(row * 45 + column)];
        if (read == glm::vec3(0.0f)) continue; // below the surface
        EXPECT_EQ(read, glm::vec3(float(bin.thetaH), float(bin.thetaD), float(bin.phiD))) << row << " " << column;
    }
}

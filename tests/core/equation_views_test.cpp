// The views of the equation that explain a material: the pixel inspector's terms, the reflection
// lobe, the directional albedo and energy normalisation, each against the formulas written out
// here independently of the code under test.
#include "phong/core/inspection.h"
#include "phong/core/lobe.h"
#include "phong/core/reference.h"
#include "phong/core/scene_json.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace phong;

namespace {

constexpr double kPi = 3.14159265358979323846;

Material glossy() {
    Material m;
    m.Od = {0.7f, 0.3f, 0.1f};
    m.Os = {0.9f, 0.8f, 1.0f};
    m.kd = 0.6f, m.ks = 0.4f, m.n = 40.0f;
    return m;
}

// The integral of max(0, c)^n (N.V) over the hemisphere of V, by brute force over a fine
// latitude-longitude grid: a check on the lobe code's change of variables.
double bruteForceSpecular(bool blinn, double n, double incidenceDeg) {
    const double i = incidenceDeg * kPi / 180.0;
    const double L[3] = {-std::sin(i), 0.0, std::cos(i)};
    constexpr int kTheta = 4000, kPhi = 800;
    double sum = 0.0;
    for (int a = 0; a < kTheta; ++a) {
        const double theta = (a + 0.5) * (kPi / 2) / kTheta;
        for (int b = 0; b < kPhi; ++b) {
            const double phi = (b + 0.5) * 2 * kPi / kPhi;
            const double V[3] = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
            double c;
            if (blinn) {
                double H[3] = {L[0] + V[0], L[1] + V[1], L[2] + V[2]};
                const double len = std::sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
                c = H[2] / len;
            } else {
                const double R[3] = {-L[0], -L[1], L[2]}; // L mirrored about N = z
                c = R[0] * V[0] + R[1] * V[1] + R[2] * V[2];
            }
            if (c > 0) sum += std::pow(c, n) * V[2] * std::sin(theta);
        }
    }
    return sum * ((kPi / 2) / kTheta) * (2 * kPi / kPhi) / L[2];
}

} // namespace

TEST(Lobe, EachSampleIsTheEquationInThePlaneOfIncidence) {
    for (const float incidence : {0.0f, 30.0f, 60.0f}) {
        for (const ShadingModel shading : {ShadingModel::Phong, ShadingModel::BlinnPhong}) {
            const Material m = glossy();
            const std::vector<LobeSample> lobe = sampleLobe(m, shading, false, incidence);
            ASSERT_EQ(lobe.size(), 181u);
            EXPECT_EQ(lobe.front().thetaDeg, -90);
            EXPECT_EQ(lobe.back().thetaDeg, 90);
            for (const LobeSample& s : lobe) {
                const double i = incidence * kPi / 180.0, t = s.thetaDeg * kPi / 180.0;
                // Phong: R is at +i, so R.V = cos(theta - i). Blinn-Phong: H bisects -i and theta.
                const double c = shading == ShadingModel::BlinnPhong ? std::cos((t - i) / 2.0) : std::cos(t - i);
                for (int ch = 0; ch < 3; ++ch) {
                    const double expected = m.kd * m.Od[ch] * std::cos(i) + m.ks * m.Os[ch] * std::pow(std::max(c, 0.0), m.n);
                    ASSERT_NEAR(s.intensity[ch], expected, 1e-5) << "theta " << s.thetaDeg << " incidence " << incidence;
                }
            }
            // The peak is on the reflection side, at the mirror angle for Phong.
            const auto peak = std::max_element(lobe.begin(), lobe.end(),
                                               [](const LobeSample& a, const LobeSample& b) { return a.intensity.r < b.intensity.r; });
            EXPECT_EQ(peak->thetaDeg, static_cast<int>(incidence));
        }
    }
}

TEST(Lobe, DiffuseAlbedoIsPiTimesKdOdAndOneWhenNormalised) {
    Material m;
    m.kd = 1.0f, m.Od = {1.0f, 0.5f, 0.25f}, m.ks = 0.0f;
    const glm::vec3 raw = directionalAlbedo(m, ShadingModel::Phong, false, 0.0f);
    EXPECT_NEAR(raw.r, kPi, 1e-5);
    EXPECT_NEAR(raw.g, kPi * 0.5, 1e-5);
    const glm::vec3 normalised = directionalAlbedo(m, ShadingModel::Phong, true, 60.0f);
    EXPECT_NEAR(normalised.r, 1.0, 1e-5);
    EXPECT_NEAR(normalised.b, 0.25, 1e-5);
}

TEST(Lobe, SpecularAlbedoMatchesTheClosedFormAndABruteForceIntegral) {
    Material m;
    m.kd = 0.0f, m.ks = 1.0f, m.Os = glm::vec3(1.0f);
    // At normal incidence Phong's lobe is centred on N: the integral of cos^n cos is 2pi/(n+2),
    // so the normalised lobe reflects exactly what it receives, for every n.
    for (const float n : {2.0f, 10.0f, 100.0f, 1000.0f}) {
        m.n = n;
        EXPECT_NEAR(directionalAlbedo(m, ShadingModel::Phong, false, 0.0f).r, 2 * kPi / (n + 2), 2e-4 * 2 * kPi / (n + 2)) << n;
        EXPECT_NEAR(directionalAlbedo(m, ShadingModel::Phong, true, 0.0f).r, 1.0, 2e-4) << n;
    }
    // Off normal incidence part of the lobe is below the horizon: less comes back.
    for (const auto& [n, incidence] : {std::pair{8.0f, 60.0f}, {30.0f, 30.0f}, {2.0f, 75.0f}}) {
        m.n = n;
        EXPECT_NEAR(directionalAlbedo(m, ShadingModel::Phong, false, incidence).r, bruteForceSpecular(false, n, incidence), 2e-3)
            << n << " at " << incidence;
        EXPECT_NEAR(directionalAlbedo(m, ShadingModel::BlinnPhong, false, incidence).r,
                    bruteForceSpecular(true, n, incidence), 2e-3)
            << "Blinn-Phong " << n << " at " << incidence;
    }
    // Phong's specular term has no L.N, so off normal incidence its normalised lobe returns more
    // than 1 of the cos(theta_i) it receives (the horizon cuts off only negative N.V): a fact of
    // the model the Material panel's warning shows.
    m.n = 8.0f;
    EXPECT_GT(directionalAlbedo(m, ShadingModel::Phong, true, 60.0f).r, 1.0f);
}

TEST(EnergyNormalisation, ScalesTheLobesAsDocumentedAndIsASceneSetting) {
    EXPECT_FLOAT_EQ(lobeScale(false, ShadingModel::Phong, 30.0f).specular, 1.0f);
    EXPECT_FLOAT_EQ(lobeScale(true, ShadingModel::Phong, 30.0f).specular, static_cast<float>(32.0 / (2 * kPi)));
    EXPECT_FLOAT_EQ(lobeScale(true, ShadingModel::Gouraud, 30.0f).specular, static_cast<float>(32.0 / (2 * kPi)));
    EXPECT_FLOAT_EQ(lobeScale(true, ShadingModel::BlinnPhong, 30.0f).specular, static_cast<float>(38.0 / (8 * kPi)));
    EXPECT_FLOAT_EQ(lobeScale(true, ShadingModel::BlinnPhong, 30.0f).diffuse, static_cast<float>(1.0 / kPi));

    Scene scene = defaultScene();
    const glm::vec3 P(0, 0, 1), N(0, 0, 1), eye(0, 0, 5);
    const LightingTerms plain = evaluateLighting(scene, P, N, eye);
    scene.normalizeEnergy = true;
    const LightingTerms normalised = evaluateLighting(scene, P, N, eye);
    const float n = scene.material().n;
    EXPECT_EQ(normalised.ambient, plain.ambient);
    EXPECT_NEAR(normalised.diffuse.r, plain.diffuse.r / kPi, 1e-6);
    EXPECT_NEAR(normalised.specular.g, plain.specular.g * (n + 2) / (2 * kPi), 1e-5);

    // A session key: written when on, and a file without it means off (the old meaning).
    const JsonContext context{"s.json", {}, nullptr};
    const Json written = toJson(scene, {});
    EXPECT_EQ(written["normalize_energy"], true);
    EXPECT_TRUE(sceneFromJson(written, Place(context, "scene")).normalizeEnergy);
    Json old = written;
    old.erase("normalize_energy");
    EXPECT_FALSE(sceneFromJson(old, Place(context, "scene")).normalizeEnergy);
}

TEST(Inspection, TheTermsAddUpToTheTotalAndALightBehindAddsNothing) {
    Scene scene = defaultScene();
    scene.lights.push_back(Light{"behind", {0.0f, 0.0f, -3.0f}, {1, 1, 1}, {1, 1, 1}, true});
    scene.lights.push_back(Light{"off", {0.0f, 3.0f, 3.0f}, {1, 1, 1}, {1, 1, 1}, false});
    const glm::vec3 P(0.0f, 0.0f, 1.0f), N(0.0f, 0.0f, 2.0f); // N need not be unit
    const PointInspection r = inspectPoint(scene, "default", P, N);
    ASSERT_EQ(r.lights.size(), 3u); // the enabled ones only
    EXPECT_EQ(r.lights[2].id, "behind");
    EXPECT_LT(r.lights[2].terms.LdotN, 0.0f);
    EXPECT_EQ(r.lights[2].terms.diffuse, glm::vec3(0.0f));
    EXPECT_EQ(r.lights[2].terms.specular, glm::vec3(0.0f));
    glm::vec3 sum = r.ambient;
    for (const LightInspection& l : r.lights) sum += l.terms.diffuse + l.terms.specular;
    EXPECT_NEAR(glm::length(sum - r.total), 0.0f, 1e-6f);
    // Each light's numbers, from the definitions.
    const Light& key = scene.lights[0];
    const glm::vec3 L = glm::normalize(key.position - P), V = glm::normalize(scene.camera.eye - P), n(0, 0, 1);
    const glm::vec3 R = 2.0f * glm::dot(n, L) * n - L;
    EXPECT_NEAR(r.lights[0].terms.LdotN, glm::dot(L, n), 1e-6f);
    EXPECT_NEAR(r.lights[0].terms.RdotV, glm::dot(R, V), 1e-6f);
    EXPECT_NEAR(r.lights[0].terms.NdotH, glm::dot(n, glm::normalize(L + V)), 1e-6f);
    const Material& m = scene.material();
    EXPECT_NEAR(r.lights[0].terms.specular.r, m.ks * m.Os.r * key.ls.r * std::pow(glm::dot(R, V), m.n), 1e-6f);
    EXPECT_EQ(r.normal, n);

    const std::uint8_t rendered[3] = {10, 20, 30};
    const Json j = inspectionJson(4, 7, &r, "sphere", rendered);
    EXPECT_EQ(j["pixel"], Json({4, 7}));
    EXPECT_TRUE(j["hit"]);
    EXPECT_EQ(j["lights"].size(), 3u);
    for (const char* field : {"id", "L_dot_N", "R_dot_V", "N_dot_H", "fatt", "diffuse", "specular"})
        EXPECT_TRUE(j["lights"][0].contains(field)) << field;
    for (const char* field : {"part", "material", "position", "normal", "view", "ambient", "total", "rendered"})
        EXPECT_TRUE(j.contains(field)) << field;
    const Json miss = inspectionJson(0, 0, nullptr, "", rendered);
    EXPECT_FALSE(miss["hit"]);
    EXPECT_FALSE(miss.contains("lights"));
}

// --headless --lobe: a preset's reflection lobe in the plane of incidence (phong/core/lobe.h),
// written as CSV for scripts or drawn as a polar plot. CPU only: no GL context is made.
#include "exit_codes.h"
#include "headless.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/lobe.h"
#include "phong/core/input_file.h"
#include "phong/core/preset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/trigonometric.hpp>

namespace phong {
namespace {

using Colour = std::array<std::uint8_t, 3>;

void plotPoint(Image& image, int x, int y, Colour c) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::copy(c.begin(), c.end(), image.pixel(x, y));
}

// A line of whole pixels, one per step along its longer axis.
void plotLine(Image& image, glm::vec2 a, glm::vec2 b, Colour c) {
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)))));
    for (int i = 0; i <= steps; ++i) {
        const glm::vec2 p = a + (b - a) * (static_cast<float>(i) / static_cast<float>(steps));
        plotPoint(image, static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)), c);
    }
}

// The polar plot: the surface along the bottom, N straight up from its centre, each outgoing
// direction's intensity as the distance from the centre (the largest channel's peak reaching the
// top), a curve per channel in its colour, the light's direction in yellow and 0.25-step rings.
Image drawLobe(const std::vector<LobeSample>& lobe, float incidenceDeg) {
    constexpr int kWidth = 640, kHeight = 340;
    Image image(kWidth, kHeight);
    for (std::size_t i = 0; i < image.rgb.size(); i += 3) image.rgb[i] = 24, image.rgb[i + 1] = 24, image.rgb[i + 2] = 28;
    const glm::vec2 origin(kWidth / 2.0f, kHeight - 10.0f);
    const float radius = kHeight - 20.0f;
    const auto at = [&](float thetaDeg, float r) {
        const float t = glm::radians(thetaDeg);
        return origin + glm::vec2(std::sin(t), -std::cos(t)) * (r * radius);
    };
    for (const float ring : {0.25f, 0.5f, 0.75f, 1.0f})
        for (int theta = -90; theta < 90; ++theta)
            plotLine(image, at(static_cast<float>(theta), ring), at(static_cast<float>(theta + 1), ring), {60, 60, 66});
    plotLine(image, origin - glm::vec2(radius, 0), origin + glm::vec2(radius, 0), {150, 150, 150}); // the surface
    plotLine(image, origin, at(0.0f, 1.0f), {90, 90, 96});                                         // N
    plotLine(image, origin, at(-incidenceDeg, 1.0f), {230, 200, 60});                              // to the light
    float peak = 0.0f;
    for (const LobeSample& s : lobe) peak = std::max({peak, s.intensity.r, s.intensity.g, s.intensity.b});
    if (peak <= 0.0f) return image;
    const Colour channel[3] = {{240, 80, 80}, {80, 220, 80}, {90, 130, 255}};
    for (int c = 0; c < 3; ++c)
        for (std::size_t i = 0; i + 1 < lobe.size(); ++i)
            plotLine(image, at(static_cast<float>(lobe[i].thetaDeg), lobe[i].intensity[c] / peak),
                     at(static_cast<float>(lobe[i + 1].thetaDeg), lobe[i + 1].intensity[c] / peak), channel[c]);
    return image;
}

std::string lobeCsv(const std::vector<LobeSample>& lobe) {
    std::string csv = "theta_deg,r,g,b\n";
    char line[96];
    for (const LobeSample& s : lobe) {
        std::snprintf(line, sizeof line, "%d,%.9g,%.9g,%.9g\n", s.thetaDeg, s.intensity.r, s.intensity.g, s.intensity.b);
        csv += line;
    }
    return csv;
}

} // namespace

int runLobe(const LobeOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.quiet);
    try {
        if (!(options.incidenceDeg >= 0.0f && options.incidenceDeg <= 90.0f))
            throw InputError("--incidence " + std::to_string(options.incidenceDeg) + ": expected degrees from the normal, 0 to 90");
        if (options.shading == ShadingModel::Gouraud)
            throw InputError("--shading gouraud: a lobe is of the equation, which Gouraud evaluates as phong does; use phong");
        Diagnostics diagnostics;
        const Material material = loadPresetOrBuiltin(options.preset, &diagnostics);
        report.warnings(diagnostics);
        const std::vector<LobeSample> lobe = sampleLobe(material, options.shading, options.normalizeEnergy, options.incidenceDeg);
        if (lowerExtension(options.outFile) == ".png") {
            writePng(options.outFile, drawLobe(lobe, options.incidenceDeg));
        } else {
            writeFileAtomically(options.outFile, lobeCsv(lobe));
        }
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    if (!options.quiet) out << "wrote " << printableName(options.outFile.string()) << "\n";
    return exit_code::kOk;
}

} // namespace phong

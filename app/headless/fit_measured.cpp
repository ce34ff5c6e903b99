// --headless --fit-measured NAME|FILE.binary --shading phong|blinn-phong --out P.json: the Phong or
// Blinn-Phong material closest to a measured one under Ngan's error (measured_fit.h), written as
// a preset with its "measured_fit" (measured_presets.h), and one JSON line of figures. Needs no GL.
#include "exit_codes.h"
#include "headless.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/json_place.h"
#include "phong/core/measured_fit.h"
#include "phong/core/measured_library.h"
#include "phong/core/measured_presets.h"
#include "phong/core/ngan_fits.h"

#include <chrono>

namespace phong {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point began) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
}

Json rgb(glm::dvec3 v) { return Json::array({v.x, v.y, v.z}); }

// The fitted preset's name: "blue-metallic-paint (Blinn-Phong fit)", a file's stem for a file.
std::string presetName(const std::string& source, ShadingModel shading) {
    const std::string base = isMerlFile(source) ? std::filesystem::path(source).stem().string() : source;
    return base + (shading == ShadingModel::BlinnPhong ? " (Blinn-Phong fit)" : " (Phong fit)");
}

} // namespace

int runFitMeasured(const FitMeasuredOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.quiet);
    try {
        checkWritableFile(options.outFile);
        std::optional<NganFit> published;
        if (options.nganFits) {
            const auto fits = loadNganFits(*options.nganFits);
            if (const auto it = fits.find(options.source); it != fits.end()) published = it->second;
        }
        auto began = std::chrono::steady_clock::now();
        MeasuredLibrary library;
        const std::shared_ptr<const MerlTable> table = library.table(options.source);
        const double tabulateMs = millisecondsSince(began);
        began = std::chrono::steady_clock::now();
        const std::vector<BrdfSample> samples = brdfErrorSamples();
        const double samplesMs = millisecondsSince(began);
        began = std::chrono::steady_clock::now();
        const MeasuredFit fit = fitMeasured(*table, samples, options.shading, presetName(options.source, options.shading));
        const double fitMs = millisecondsSince(began);

        MeasuredPreset preset{fit.material, options.source, options.shading, fit.error, std::nullopt};
        const bool half = options.shading == ShadingModel::BlinnPhong;
        if (published) preset.nganError = brdfError(*table, samples, published->brdf(half));
        saveMeasuredPreset(options.outFile, preset);

        Json line{{"source", toJsonText(options.source)},
                  {"shading", std::string(toString(options.shading))},
                  {"error", fit.error},
                  {"ngan_error", preset.nganError ? Json(*preset.nganError) : Json(nullptr)},
                  {"n", fit.brdf.n},
                  {"ngan_n", published ? Json(published->sharpness) : Json(nullptr)},
                  {"diffuse", rgb(fit.brdf.diffuse)},
                  {"specular", rgb(fit.brdf.specular)},
                  {"evaluations", fit.evaluations},
                  {"ms", fitMs},
                  {"samples_ms", samplesMs},
                  {"tabulate_ms", tabulateMs},
                  {"out", toJsonText(options.outFile.string())}};
        out << jsonLineText(line, "the fit's report") << "\n";
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    return exit_code::kOk;
}

} // namespace phong

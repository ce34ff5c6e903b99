// --headless --fit: "make my material look like this". The scene is drawn once to read its
// surfaces (a point, a normal and a material per pixel, PhongRenderer::readSurfaces); the core
// fits the material to the reference's pixels there (phong/core/material_fit.h).
#include "exit_codes.h"
#include "fit_samples.h"
#include "headless.h"
#include "headless_gpu.h"
#include "render_error.h"
#include "report.h"

#include "phong/core/atomic_file.h"
#include "phong/core/json_place.h"
#include "phong/core/material_fit.h"
#include "phong/core/preset.h"

#include <chrono>
#include <map>

namespace phong {
namespace {

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// The fitted material's id: the one asked for, or the one the most covered pixels show.
int chosenMaterial(const Scene& scene, const std::vector<PhongRenderer::SurfacePixel>& pixels, const std::optional<std::string>& id) {
    if (id) {
        const int index = scene.materialIndex(*id);
        if (index < 0) {
            std::string ids;
            for (const auto& [name, m] : scene.materials) ids += (ids.empty() ? "" : ", ") + name;
            throw InputError("--material " + quote(*id) + ": the scene has no such material (it has " + ids + ")");
        }
        return index;
    }
    std::map<int, std::size_t> count;
    for (const auto& p : pixels) ++count[p.material];
    int best = 0;
    std::size_t most = 0;
    for (const auto& [index, n] : count)
        if (n > most) most = n, best = index;
    return best;
}

const std::string& idOfIndex(const Scene& scene, int index) {
    auto it = scene.materials.begin();
    std::advance(it, index);
    return it->first;
}

} // namespace

int runFit(const FitOptions& options, std::ostream& out, std::ostream& err) {
    const Report report(err, options.common.quiet);
    Diagnostics diagnostics;
    Image reference, mask;
    Scene scene;
    MeshCache meshes;
    HeadlessCommon common = options.common;
    int scaledBy = 1;
    try {
        reference = readPng(options.reference);
        common.size = {reference.width, reference.height};
        if (options.sizeGiven && (options.sizeGiven->width != reference.width || options.sizeGiven->height != reference.height))
            throw InputError(located(options.reference.string(), "the reference is " + sizeText(reference.width, reference.height) +
                                                                     ", not the --size " +
                                                                     sizeText(options.sizeGiven->width, options.sizeGiven->height)));
        if (options.mask) {
            mask = readPng(*options.mask);
            if (mask.width != reference.width || mask.height != reference.height)
                throw InputError(located(options.mask->string(), "the mask is " + sizeText(mask.width, mask.height) +
                                                                     " and the reference " + sizeText(reference.width, reference.height)));
        }
        // A reference over kMaxFitSide is fitted at a whole fraction of its size (fit_samples.h).
        FitImages bounded = boundedFitImages(std::move(reference), std::move(mask));
        reference = std::move(bounded.reference);
        mask = std::move(bounded.mask);
        scaledBy = bounded.factor;
        common.size = {reference.width, reference.height};
        StillOptions still = options.scene;
        still.common = common;
        still.sessionFinal = true; // --scene S: the scene at the end of S
        scene = stillScene(still, meshes, diagnostics);
        checkWritableFile(options.outFile);
    } catch (const InputError& e) {
        report.warnings(diagnostics);
        report.error(e.what());
        return exit_code::kBadInput;
    }
    report.warnings(diagnostics);

    std::vector<PhongRenderer::SurfacePixel> pixels;
    std::shared_ptr<const EnvironmentLighting> environment; // as the renderer draws it
    try {
        HeadlessGpu gpu(common);
        gpu.meshes() = std::move(meshes);
        pixels = gpu.readSurfaces(scene);
        environment = gpu.renderer().environmentLighting(scene);
    } catch (const RenderError& e) {
        report.error(std::string("cannot render: ") + e.what());
        return exit_code::kNoContext;
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }

    try {
        const int material = chosenMaterial(scene, pixels, options.material);
        const std::vector<FitSample> samples = fitPixels(pixels, material, reference, options.mask ? &mask : nullptr).samples;
        const std::string& id = idOfIndex(scene, material);
        if (samples.empty())
            throw InputError(located(options.reference.string(), "no pixel of the model shows material " + quote(id) +
                                                                     (options.mask ? " inside the mask" : "") + ": nothing to fit"));
        const auto began = std::chrono::steady_clock::now();
        const FitResult fit = fitMaterial(scene, scene.material(id), samples, {}, environment.get());
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
        savePreset(options.outFile, fit.material);
        const std::string warning = fitTrustWarning(pixels, scene, reference, options.mask ? &mask : nullptr, fit.rmse);
        if (!warning.empty()) report.warning(options.reference.string() + ": " + warning);
        Json line{{"rmse", fit.rmse}, {"p99_error", fit.p99Error}, {"n", fit.material.n}, {"iterations", fit.iterations},
                  {"ms", ms}, {"pixels", samples.size()}, {"material", id},
                  {"warning", warning.empty() ? Json(nullptr) : Json(warning)}, {"scaled_by", scaledBy}};
        out << jsonLineText(line, "the fit's report") << "\n";
    } catch (const InputError& e) {
        report.error(e.what());
        return exit_code::kBadInput;
    }
    return exit_code::kOk;
}

} // namespace phong

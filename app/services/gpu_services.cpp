#include "gpu_services.h"

#include "fit_samples.h"
#include "image.h"
#include "panorama_thumbnail.h"
#include "render_error.h"

#include <algorithm>
#include <cstdint>

namespace phong {

DrawOptions GpuServices::drawOptionsFor(const EditorContext& c) {
    DrawOptions options{c.viewport.lightMarkers, c.viewport.wireframe, c.viewport.highlightedLight};
    options.hoveredLight = c.viewport.hoveredLight;
    const std::span<const MeshPart> parts = c.parts();
    for (std::size_t i = 0; i < parts.size() && !c.selectedPart.empty(); ++i)
        if (parts[i].name == c.selectedPart) options.outlinedPart = static_cast<int>(i);
    options.outlineWidth = std::max(2.0f, 2.0f * c.viewport.pixelScale);
    options.soloLight = c.viewport.soloLight;
    options.drawMaps = c.viewport.drawMaps;
    options.sampleEnvironment = c.viewport.convergeEnvironment;
    return options;
}

ViewportCompare GpuServices::compareFor(const EditorContext& c) {
    if (!c.compare.holding) return {};
    return ViewportCompare{&c.compare.held, c.compare.split, c.compare.difference, c.compare.gain};
}

EditorServices::SurfaceSample GpuServices::probeViewport(int x, int y, int width, int height) {
    if (!context_) return {};
    try {
        const std::optional<PhongRenderer::SurfaceProbe> p =
            renderer_.probe(context_->document.scene(), width, height, x, y, context_->viewport.drawMaps);
        if (!p) return {};
        return SurfaceSample{true, p->position, p->normal, p->part, p->texcoords, p->vertexColour};
    } catch (const RenderError&) {
        return {};
    }
}

bool GpuServices::drawnViewportPixel(int x, int y, int width, int height, std::uint8_t rgb[3]) {
    const OffscreenTarget* drawn = viewport_.sceneTarget();
    if (!drawn || drawn->width() != width || drawn->height() != height || x < 0 || y < 0 || x >= width || y >= height)
        return false;
    drawn->readPixel(x, y, rgb);
    return true;
}

int GpuServices::pickPart(int x, int y, int width, int height) {
    if (!context_) return -1;
    try {
        return renderer_.pickPart(context_->document.scene(), width, height, x, y);
    } catch (const RenderError&) {
        return -1;
    }
}

ImTextureID GpuServices::thumbnail(std::string_view key, const Material& material, ShadingModel shading, bool normalizeEnergy) {
    try {
        return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(thumbnails_.texture(key, material, shading, normalizeEnergy)));
    } catch (const RenderError&) {
        return nullptr; // the panel shows a plain swatch instead
    }
}

namespace {

ImTextureID textureId(const ImageTexture& t) { return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.id())); }

} // namespace

std::string GpuServices::startFit(const FitRequest& request) {
    if (!context_) return "no scene attached";
    if (fitJob_.running()) return "a fit is already running";
    try {
        Image reference = readPng(request.reference);
        Image mask;
        if (!request.mask.empty()) {
            mask = readPng(request.mask);
            if (mask.width != reference.width || mask.height != reference.height)
                return request.mask.string() + ": the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                       " and the reference " + std::to_string(reference.width) + "x" + std::to_string(reference.height);
        }
        FitImages bounded = boundedFitImages(std::move(reference), std::move(mask)); // a large reference at a fraction of its size
        reference = std::move(bounded.reference);
        mask = std::move(bounded.mask);
        const Scene& scene = context_->document.scene();
        const int material = scene.materialIndex(request.materialId);
        if (material < 0) return "no material " + request.materialId + " in the scene";
        const std::vector<PhongRenderer::SurfacePixel> surfaces = renderer_.readSurfaces(scene, reference.width, reference.height);
        FitPixels fit = fitPixels(surfaces, material, reference, mask.rgb.empty() ? nullptr : &mask);
        if (fit.samples.empty())
            return request.reference.string() + ": no pixel of the model shows material " + request.materialId +
                   (mask.rgb.empty() ? "" : " inside the mask") + " at this camera";
        referenceTexture_.upload(reference);
        fitStatus_.reference = textureId(referenceTexture_);
        fitStatus_.difference = nullptr;
        fitStatus_.width = reference.width;
        fitStatus_.height = reference.height;
        fitStatus_.pixels = fit.samples.size();
        fitStatus_.materialId = request.materialId;
        fitStatus_.running = true;
        fitStatus_.progress = 0.0f;
        fitJob_.start(scene, *scene.findMaterial(request.materialId), std::move(fit.samples), std::move(fit.positions),
                      reference.width, reference.height, renderer_.environmentLighting(scene));
        // What the trust check needs once the fit is done, kept from this frame's surfaces.
        fitCheck_ = FitCheck{surfaces, scene, std::move(reference), std::move(mask)};
        fitStatus_.warning.clear();
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

const EditorServices::FitStatus& GpuServices::fitStatus() {
    fitStatus_.progress = fitJob_.progress();
    if (std::optional<FitJob::Outcome> outcome = fitJob_.collect()) {
        fitStatus_.running = false;
        fitStatus_.result = outcome->result;
        fitStatus_.ms = outcome->ms;
        fitStatus_.warning = outcome->result.cancelled ? std::string()
                                                       : fitTrustWarning(fitCheck_.surfaces, fitCheck_.scene, fitCheck_.reference,
                                                                         fitCheck_.mask.rgb.empty() ? nullptr : &fitCheck_.mask,
                                                                         outcome->result.rmse);
        fitCheck_ = FitCheck{};
        differenceTexture_.upload(outcome->difference);
        fitStatus_.difference = textureId(differenceTexture_);
        ++fitStatus_.finished;
    }
    return fitStatus_;
}

std::string GpuServices::saveViewportScreenshot(const std::filesystem::path& path, int width, int height) {
    if (!context_) return "no scene attached";
    try {
        Image image;
        // The viewport alone: no panels (it is drawn offscreen) and no light markers, which are
        // handles for editing, not part of the picture. The wireframe overlay is kept: it is.
        DrawOptions options = drawOptionsFor(*context_);
        options.lightMarkers = false;
        options.highlightedLight = -1;
        options.hoveredLight = -1;
        options.outlinedPart = -1; // the selection is a handle too
        renderToImage(renderer_, context_->document.scene(), width, height, 4, options, image);
        writePng(path, image);
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

ImTextureID GpuServices::imagePreview(const std::filesystem::path& path, int& width, int& height) {
    if (path != previewPath_ || previewPanorama_) { // a new file: read once, not per frame
        previewPath_ = path;
        previewPanorama_ = false;
        previewOk_ = false;
        try {
            previewTexture_.upload(readPng(path));
            previewOk_ = true;
        } catch (const std::exception&) {
            // Not a readable PNG: no preview, and the browser says nothing more (Open reports it).
        }
    }
    width = previewTexture_.width(), height = previewTexture_.height();
    return previewOk_ ? textureId(previewTexture_) : nullptr;
}

ImTextureID GpuServices::panoramaPreview(const std::filesystem::path& path, int& width, int& height) {
    if (path != previewPath_ || !previewPanorama_) { // a new file: read and reduced once, not per frame
        previewPath_ = path;
        previewPanorama_ = true;
        previewOk_ = false;
        try {
            const EnvironmentImage panorama = loadEnvironmentImage(path);
            previewTexture_.upload(panoramaThumbnail(panorama));
            panoramaWidth_ = panorama.width, panoramaHeight_ = panorama.height;
            previewOk_ = true;
        } catch (const std::exception&) {
            // Not a readable panorama: no preview (choosing it says why, as a drop does).
        }
    }
    width = panoramaWidth_, height = panoramaHeight_; // the file's size; the thumbnail has its 2:1
    return previewOk_ ? textureId(previewTexture_) : nullptr;
}

EditorServices::MapImage GpuServices::mapImage(const std::string& path, bool colour) {
    const SceneTextures::Uploaded t = renderer_.mapTexture(path, colour);
    MapImage image;
    image.texture = t.texture ? reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t.texture)) : nullptr;
    image.width = t.width;
    image.height = t.height;
    if (!t.texture) image.problem = renderer_.textures().problem(path);
    else if (!colour) image.normalMap = renderer_.textures().holdsNormalMap(path); // worked out once per image
    return image;
}

bool GpuServices::anyMapUnavailable(const Material& material) const {
    for (const auto& map : material.maps.slots)
        if (map && renderer_.mapUnavailable(map->path)) return true;
    return false;
}

std::vector<std::string> GpuServices::takeRenderProblems() {
    std::vector<std::string> problems = renderer_.takeTextureProblems();
    // The thumbnails draw with their own renderer: a map it cannot read is the same problem,
    // said once by the viewport's.
    thumbnails_.renderer().takeTextureProblems();
    return problems;
}

std::vector<std::string> GpuServices::takeRenderNotes() {
    thumbnails_.renderer().takeNotes(); // said once, by the viewport's renderer
    return renderer_.takeNotes();
}

std::string GpuServices::reloadShaders() {
    try {
        renderer_.reloadShaders();
        viewport_.reloadShaders(source_);
        return "";
    } catch (const RenderError& e) {
        return e.what();
    }
}

} // namespace phong

#include "headless_gpu.h"

#include "phong/core/inspection.h"

#include <charconv>

namespace phong {
namespace {

ShaderSource shaderSourceFor(const HeadlessCommon& common) {
    return common.shaderDir ? ShaderSource(*common.shaderDir) : ShaderSource();
}

bool checkTargetFits(const HeadlessCommon& common) {
    if (const std::string problem = offscreenSamplesProblem(common.samples); !problem.empty())
        throw InputError("--msaa " + problem);
    if (const std::string problem = offscreenSizeProblem(common.size.width, common.size.height, common.samples); !problem.empty())
        throw InputError("--size " + problem);
    return true;
}

} // namespace

HeadlessGpu::HeadlessGpu(const HeadlessCommon& common)
    : targetFits_(checkTargetFits(common)), renderer_(shaderSourceFor(common)),
      target_(common.size.width, common.size.height, common.samples), shaderSource_(shaderSourceFor(common)) {
    drawOptions_.lightMarkers = common.lightMarkers;
    errors_.throwIfAny("start-up");
}

void HeadlessGpu::draw(const Scene& scene) {
    upload_.sync(renderer_, meshes_, scene.model);
    renderer_.draw(scene, target_.renderTarget(), drawOptions_);
    errors_.throwIfAny("drawing");
}

void HeadlessGpu::drawAsViewport(const Scene& scene, bool refine) {
    upload_.sync(renderer_, meshes_, scene.model);
    if (!viewport_) viewport_ = std::make_unique<ViewportRenderer>(shaderSource_);
    viewport_->setRefinement(refine);
    viewport_->draw(renderer_, scene, drawOptions_, target_.renderTarget());
    errors_.throwIfAny("drawing");
}

void HeadlessGpu::renderConverged(const Scene& scene, Image& image, bool sampleEnvironment) {
    upload_.sync(renderer_, meshes_, scene.model);
    if (!viewport_) viewport_ = std::make_unique<ViewportRenderer>(shaderSource_);
    const OffscreenTarget* target = &target_;
    if (target_.renderTarget().samples > 0) {
        if (!singleSampled_) singleSampled_ = std::make_unique<OffscreenTarget>(target_.width(), target_.height(), 0);
        target = singleSampled_.get();
    }
    viewport_->setRefinement(true);
    DrawOptions options = drawOptions_;
    options.sampleEnvironment = sampleEnvironment;
    do {
        viewport_->draw(renderer_, scene, options, target->renderTarget());
    } while (viewport_->refining());
    errors_.throwIfAny("drawing");
    target->read(image);
    errors_.throwIfAny("reading the image back");
}

void HeadlessGpu::render(const Scene& scene, Image& image) {
    draw(scene);
    target_.read(image);
    errors_.throwIfAny("reading the image back");
}

std::vector<PhongRenderer::SurfacePixel> HeadlessGpu::readSurfaces(const Scene& scene) {
    upload_.sync(renderer_, meshes_, scene.model);
    std::vector<PhongRenderer::SurfacePixel> pixels = renderer_.readSurfaces(scene, target_.width(), target_.height());
    errors_.throwIfAny("reading the surfaces");
    return pixels;
}

Json HeadlessGpu::inspect(const Scene& scene, const Image& image, int x, int y) {
    const std::optional<PhongRenderer::SurfaceProbe> surface = renderer_.probe(scene, image.width, image.height, x, image.height - 1 - y);
    errors_.throwIfAny("inspecting a pixel");
    if (!surface) return inspectionJson(x, y, nullptr, "", image.pixel(x, y));
    std::string part, materialId(kDefaultMaterialId);
    if (surface->part >= 0) {
        const MeshPart& p = renderer_.parts()[static_cast<std::size_t>(surface->part)];
        part = p.name;
        materialId = scene.materialIdForPart(p.name, p.material);
    }
    const std::shared_ptr<const EnvironmentLighting> environment = renderer_.environmentLighting(scene);
    const PointInspection terms = inspectPoint(scene, materialId, surface->position, surface->normal, surface->texcoords,
                                               &renderer_.textures(), shadowRays_.forScene(scene, meshes_), environment.get(),
                                               surface->vertexColour);
    return inspectionJson(x, y, &terms, part, image.pixel(x, y));
}

std::optional<PixelPosition> parsePixelPosition(const std::string& text) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) return std::nullopt;
    PixelPosition p;
    const char* begin = text.data();
    const auto x = std::from_chars(begin, begin + comma, p.x);
    const auto y = std::from_chars(begin + comma + 1, begin + text.size(), p.y);
    if (x.ec != std::errc() || x.ptr != begin + comma || y.ec != std::errc() || y.ptr != begin + text.size()) return std::nullopt;
    return p;
}

std::optional<ImageSize> parseImageSize(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) return std::nullopt;
    ImageSize size;
    const char* begin = text.data();
    const auto w = std::from_chars(begin, begin + x, size.width);
    const auto h = std::from_chars(begin + x + 1, begin + text.size(), size.height);
    if (w.ec != std::errc() || w.ptr != begin + x || h.ec != std::errc() || h.ptr != begin + text.size()) return std::nullopt;
    if (size.width < 1 || size.height < 1 || size.width > kMaxImageSide || size.height > kMaxImageSide) return std::nullopt;
    return size;
}

} // namespace phong

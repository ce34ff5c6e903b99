#include "headless_gpu.h"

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

void HeadlessGpu::drawAsViewport(const Scene& scene) {
    upload_.sync(renderer_, meshes_, scene.model);
    if (!viewport_) viewport_ = std::make_unique<ViewportRenderer>(shaderSource_);
    viewport_->draw(renderer_, scene, drawOptions_, target_.renderTarget());
    errors_.throwIfAny("drawing");
}

void HeadlessGpu::render(const Scene& scene, Image& image) {
    draw(scene);
    target_.read(image);
    errors_.throwIfAny("reading the image back");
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

#include "render_frame.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <limits>

namespace phong {

RenderFrame RenderFrame::of(const Scene& scene, const RenderTarget& target, const glm::mat4& normalization) {
    RenderFrame f;
    f.target = target;
    f.covered = PixelRect{0, 0, target.width, target.height};
    f.view = scene.camera.view();
    f.projection = scene.camera.projection(static_cast<float>(target.width) / static_cast<float>(std::max(target.height, 1)));
    f.modelView = f.view * scene.transform.matrix() * normalization;
    f.inverseProjection = glm::inverse(f.projection);
    f.normalMatrix = glm::inverseTranspose(glm::mat3(f.modelView));
    f.eyeToWorld = glm::transpose(glm::mat3(f.view)); // the view is rigid
    return f;
}

void RenderFrame::jitter(glm::vec2 pixels) {
    if (pixels.x == 0.0f && pixels.y == 0.0f) return; // leaves the plain frame's matrices bit for bit
    // Normalised device coordinates span 2 over the target's width and height.
    glm::mat4 shift(1.0f);
    shift[3][0] = 2.0f * pixels.x / static_cast<float>(std::max(target.width, 1));
    shift[3][1] = 2.0f * pixels.y / static_cast<float>(std::max(target.height, 1));
    projection = shift * projection;
    inverseProjection = glm::inverse(projection);
}

PixelRect RenderFrame::coverageOf(const Bounds& b) const {
    const PixelRect whole{0, 0, target.width, target.height};
    const glm::mat4 clipFromModel = projection * modelView;
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? b.max.x : b.min.x, (corner & 2) ? b.max.y : b.min.y, (corner & 4) ? b.max.z : b.min.z);
        const glm::vec4 clip = clipFromModel * glm::vec4(p, 1.0f);
        // At or behind the eye the projection wraps around: the box's image is not the corners' extent.
        if (!(clip.w > 1e-6f)) return whole;
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        lo = glm::min(lo, ndc), hi = glm::max(hi, ndc);
    }
    const glm::vec2 size(static_cast<float>(target.width), static_cast<float>(target.height));
    // A pixel is covered when its centre is inside a triangle: a pixel's margin each side is
    // conservative against rounding in the corners' projection.
    const glm::vec2 from = glm::floor((lo * 0.5f + 0.5f) * size) - 1.0f;
    const glm::vec2 to = glm::ceil((hi * 0.5f + 0.5f) * size) + 1.0f;
    if (!(from.x < to.x && from.y < to.y)) return whole; // NaN corners: no claim
    const int x0 = static_cast<int>(glm::clamp(from.x, 0.0f, size.x)), y0 = static_cast<int>(glm::clamp(from.y, 0.0f, size.y));
    const int x1 = static_cast<int>(glm::clamp(to.x, 0.0f, size.x)), y1 = static_cast<int>(glm::clamp(to.y, 0.0f, size.y));
    return PixelRect{x0, y0, x1 - x0, y1 - y0};
}

glm::vec3 RenderFrame::worldPointAt(const glm::mat4& worldFromEye, int x, int y, float depth) const {
    const glm::vec4 ndc((static_cast<float>(x) + 0.5f) / static_cast<float>(target.width) * 2.0f - 1.0f,
                        (static_cast<float>(y) + 0.5f) / static_cast<float>(target.height) * 2.0f - 1.0f,
                        depth * 2.0f - 1.0f, 1.0f);
    const glm::vec4 eye = inverseProjection * ndc;
    return glm::vec3(worldFromEye * glm::vec4(glm::vec3(eye) / eye.w, 1.0f));
}

} // namespace phong

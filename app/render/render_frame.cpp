#include "render_frame.h"

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>

namespace phong {

RenderFrame RenderFrame::of(const Scene& scene, const RenderTarget& target, const glm::mat4& normalization) {
    RenderFrame f;
    f.target = target;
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

glm::vec3 RenderFrame::worldPointAt(const glm::mat4& worldFromEye, int x, int y, float depth) const {
    const glm::vec4 ndc((static_cast<float>(x) + 0.5f) / static_cast<float>(target.width) * 2.0f - 1.0f,
                        (static_cast<float>(y) + 0.5f) / static_cast<float>(target.height) * 2.0f - 1.0f,
                        depth * 2.0f - 1.0f, 1.0f);
    const glm::vec4 eye = inverseProjection * ndc;
    return glm::vec3(worldFromEye * glm::vec4(glm::vec3(eye) / eye.w, 1.0f));
}

} // namespace phong

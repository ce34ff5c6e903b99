#include "thumbnail_cache.h"

#include <algorithm>

namespace phong {

ThumbnailCache::ThumbnailCache(int size, ShaderSource source) : size_(size), renderer_(std::move(source)) {
    renderer_.setMesh(makeSphere(48, 24), glm::mat4(1.0f));
    scene_ = defaultScene();
    scene_.camera.eye = {0.0f, 0.0f, 3.0f};
    scene_.camera.fovYDeg = 42.0f;
    scene_.background = {0.16f, 0.16f, 0.18f};
    scene_.ambient = glm::vec3(0.4f); // the OpenGL-era tables assume a bright ambient
}

GLuint ThumbnailCache::texture(const Material& material) {
    auto it = std::find_if(targets_.begin(), targets_.end(), [&](const auto& entry) { return entry.first == material; });
    if (it == targets_.end()) {
        GLint previous = 0;
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
        GLint viewport[4];
        glGetIntegerv(GL_VIEWPORT, viewport);
        auto target = std::make_unique<OffscreenTarget>(size_, size_, 4);
        scene_.material = material;
        target->bind();
        renderer_.draw(scene_, size_, size_);
        target->resolve();
        glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        targets_.emplace_back(material, std::move(target));
        it = targets_.end() - 1;
    }
    return it->second->texture();
}

} // namespace phong

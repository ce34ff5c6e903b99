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

GLuint ThumbnailCache::texture(std::string_view key, const Material& material) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
    if (it != entries_.end() && it->material == material) return it->target->texture();
    if (it == entries_.end()) {
        entries_.push_back(Entry{std::string(key), material, std::make_unique<OffscreenTarget>(size_, size_, 4)});
        it = entries_.end() - 1;
    }
    it->material = material;
    // Thumbnails are asked for in the middle of building the UI: its framebuffer comes back.
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    scene_.material() = material;
    renderer_.draw(scene_, it->target->renderTarget());
    it->target->resolve();
    ++renders_;
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    return it->target->texture();
}

} // namespace phong

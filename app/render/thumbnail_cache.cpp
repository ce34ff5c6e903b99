#include "thumbnail_cache.h"

#include "phong/core/reference.h"

#include <algorithm>

namespace phong {
namespace {

constexpr float kThumbnailEnvironment = 0.3f; // the studio's intensity under normalised lobes
// A measured material samples the studio (it has no prefiltered lobe): a tile is drawn once, so
// it takes the sets a converged view spreads over many frames.
constexpr int kThumbnailMeasuredSets = 128;

} // namespace

ThumbnailCache::ThumbnailCache(int size, ShaderSource source) : size_(size), renderer_(std::move(source)) {
    renderer_.setMesh(makeSphere(48, 24), glm::mat4(1.0f));
    scene_ = defaultScene();
    scene_.camera.eye = {0.0f, 0.0f, 3.0f};
    scene_.camera.fovYDeg = 42.0f;
    scene_.background = {0.16f, 0.16f, 0.18f};
    scene_.ambient = glm::vec3(0.1f); // the OpenGL-era tables assume some ambient; the studio gives the rest
    // Under the built-in studio, as a new scene is, so a metal has something to reflect (gold
    // without it is black with a dot), shown as the viewport shows a new scene.
    scene_.environment.file = "studio";
    scene_.output = OutputEncoding::Srgb;
    scene_.toneMap = ToneMap::Neutral;
    scene_.background = decodeSrgb(scene_.background);
    lights_ = scene_.lights;
}

GLuint ThumbnailCache::texture(std::string_view key, const Material& material, ShadingModel shading, bool normalizeEnergy) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
    if (it != entries_.end() && it->material == material && it->shading == shading && it->normalizeEnergy == normalizeEnergy)
        return it->target->texture();
    if (it == entries_.end()) {
        entries_.push_back(Entry{std::string(key), material, shading, normalizeEnergy, std::make_unique<OffscreenTarget>(size_, size_, 4)});
        it = entries_.end() - 1;
    }
    it->material = material;
    it->shading = shading;
    it->normalizeEnergy = normalizeEnergy;
    scene_.shading = shading;
    scene_.normalizeEnergy = normalizeEnergy;
    // Normalised lobes, and a measured BRDF, reflect 1/pi of what the seed's lobes do under the
    // same light: the lights are pi times brighter for them, so a white albedo looks white, as in
    // the unnormalised tiles.
    constexpr float kPi = 3.14159265358979f;
    const float scale = normalizeEnergy || !material.measured.empty() ? kPi : 1.0f;
    for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
        scene_.lights[i].ld = lights_[i].ld * scale;
        scene_.lights[i].ls = lights_[i].ls * scale;
    }
    // The environment's diffuse light is E(N), pi times a normalised lobe's: scaled to match.
    scene_.environment.intensity = kThumbnailEnvironment * scale / kPi;
    // Thumbnails are asked for in the middle of building the UI: its framebuffer comes back.
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    scene_.material() = material;
    DrawOptions options;
    options.sampleEnvironment = !material.measured.empty();
    options.environmentSets = kThumbnailMeasuredSets;
    renderer_.draw(scene_, it->target->renderTarget(), options);
    it->target->resolve();
    ++renders_;
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    return it->target->texture();
}

} // namespace phong

#include "environment_textures.h"

#include "phong/core/diagnostics.h"

#include <vector>

namespace phong {

void EnvironmentTextures::update(const Scene& scene) {
    const std::string& file = scene.environment.file;
    if (file == file_ && scene.environment.sun == sun_) return;
    file_ = file;
    sun_ = scene.environment.sun;
    lighting_.reset();
    if (file.empty()) return;
    std::shared_ptr<const EnvironmentLighting> lighting;
    try {
        Diagnostics diagnostics;
        lighting = library_->lighting(scene.environment, &diagnostics);
        for (const std::string& w : diagnostics.warnings) problems_.push_back(w);
    } catch (const InputError& e) {
        problems_.push_back(std::string(e.what()) + " (the scene is drawn without its environment)");
        return;
    }
    if (!texture_) texture_ = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGB16F, lighting->width(), lighting->height(), kEnvironmentLevels, 0, GL_RGB, GL_FLOAT,
                 lighting->texels().data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    if (!horizon_) { // the same for every image: once
        horizon_ = gl::Texture::create();
        glBindTexture(GL_TEXTURE_2D, horizon_.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, kHorizonElevations, kEnvironmentLevels, 0, GL_RED, GL_FLOAT, lighting->horizon().data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    lighting_ = std::move(lighting);
}

void EnvironmentTextures::bind() const {
    glActiveTexture(GL_TEXTURE0 + kEnvironmentUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    glActiveTexture(GL_TEXTURE0 + kHorizonUnit);
    glBindTexture(GL_TEXTURE_2D, horizon_.id());
    glActiveTexture(GL_TEXTURE0);
}

} // namespace phong

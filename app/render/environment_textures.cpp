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
    uploadDistribution(lighting->distribution());
    lighting_ = std::move(lighting);
}

void EnvironmentTextures::uploadDistribution(const EnvironmentDistribution& distribution) {
    const EnvironmentImage& radiance = distribution.radiance();
    const int w = radiance.width, h = radiance.height;
    // The radiance in GL's row order (row 0 at the bottom: v = 0, straight down), read bilinearly
    // by direction as the chain is; the tables as they are (rows from the top), read by index.
    std::vector<float> rows(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3u);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec3& c = radiance.at(x, h - 1 - y);
            const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3u;
            rows[at] = c.r, rows[at + 1] = c.g, rows[at + 2] = c.b;
        }
    const auto upload = [](gl::Texture& texture, GLint internalFormat, GLenum format, int width, int height, const float* data,
                           GLint filter, GLint wrapS) {
        if (!texture) texture = gl::Texture::create();
        glBindTexture(GL_TEXTURE_2D, texture.id());
        glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, width, height, 0, format, GL_FLOAT, data);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapS);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    };
    upload(sampleRadiance_, GL_RGB32F, GL_RGB, w, h, rows.data(), GL_LINEAR, GL_REPEAT);
    upload(sampleProbability_, GL_R32F, GL_RED, w, h, distribution.texelProbability().data(), GL_NEAREST, GL_CLAMP_TO_EDGE);
    upload(sampleRows_, GL_R32F, GL_RED, h, 1, distribution.rowCdf().data(), GL_NEAREST, GL_CLAMP_TO_EDGE);
    upload(sampleColumns_, GL_R32F, GL_RED, w, h, distribution.columnCdf().data(), GL_NEAREST, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void EnvironmentTextures::bind() const {
    glActiveTexture(GL_TEXTURE0 + kEnvironmentUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    glActiveTexture(GL_TEXTURE0 + kHorizonUnit);
    glBindTexture(GL_TEXTURE_2D, horizon_.id());
    for (const auto& [unit, texture] : {std::pair{kSampleRadianceUnit, &sampleRadiance_}, std::pair{kSampleProbabilityUnit, &sampleProbability_},
                                        std::pair{kSampleRowsUnit, &sampleRows_}, std::pair{kSampleColumnsUnit, &sampleColumns_}}) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        glBindTexture(GL_TEXTURE_2D, texture->id());
    }
    glActiveTexture(GL_TEXTURE0);
}

} // namespace phong

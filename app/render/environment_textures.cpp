#include "environment_textures.h"

#include "phong/core/diagnostics.h"

#include <vector>

namespace phong {

void EnvironmentTextures::update(const Scene& scene) {
    const std::string& file = scene.environment.file;
    if (file == file_) return;
    file_ = file;
    ready_ = false;
    if (file.empty()) return;
    EnvironmentImage image;
    try {
        Diagnostics diagnostics;
        image = environmentImage(scene.environment, &diagnostics);
        for (const std::string& w : diagnostics.warnings) problems_.push_back(w);
    } catch (const InputError& e) {
        problems_.push_back(std::string(e.what()) + " (the scene is drawn without its environment)");
        return;
    }
    const EnvironmentLobes lobes = environmentLobes(image); // the GPU's copy is all that is kept
    // Every level at the largest level's size: a 2D array's layers are one size, and a level's
    // values vary no faster than its lobe, so bilinear resampling keeps them.
    int width = 0, height = 0;
    for (const EnvironmentImage& level : lobes.levels) width = std::max(width, level.width), height = std::max(height, level.height);
    std::vector<float> texels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3u * kEnvironmentLevels);
    for (int k = 0; k < kEnvironmentLevels; ++k) {
        const EnvironmentImage& level = lobes.levels[static_cast<std::size_t>(k)];
        for (int y = 0; y < height; ++y) // GL's row 0 is the bottom: v = 0, straight down
            for (int x = 0; x < width; ++x) {
                const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(width), (static_cast<float>(y) + 0.5f) / static_cast<float>(height));
                const glm::vec3 c = level.width == width ? level.at(x, height - 1 - y) : level.sample(uv);
                float* out = &texels[((static_cast<std::size_t>(k) * static_cast<std::size_t>(height) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3u];
                out[0] = c.r, out[1] = c.g, out[2] = c.b;
            }
    }
    if (!texture_) texture_ = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGB16F, width, height, kEnvironmentLevels, 0, GL_RGB, GL_FLOAT, texels.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    if (!horizon_) { // the same for every image: once
        const std::vector<float> table = horizonTable(kHorizonElevations);
        horizon_ = gl::Texture::create();
        glBindTexture(GL_TEXTURE_2D, horizon_.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, kHorizonElevations, kEnvironmentLevels, 0, GL_RED, GL_FLOAT, table.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    ready_ = true;
}

void EnvironmentTextures::bind() const {
    glActiveTexture(GL_TEXTURE0 + kEnvironmentUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    glActiveTexture(GL_TEXTURE0 + kHorizonUnit);
    glBindTexture(GL_TEXTURE_2D, horizon_.id());
    glActiveTexture(GL_TEXTURE0);
}

} // namespace phong

#pragma once
// Small rendered spheres for the preset and material lists: one texture per key (a preset, a
// scene material), rendered on first request and again only when the material under that key
// changes (into the same texture: an edit allocates nothing). Has its own renderer (a sphere mesh)
// so the scene's mesh is never swapped out.
#include "offscreen_target.h"
#include "phong_renderer.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

class ThumbnailCache {
public:
    explicit ThumbnailCache(int size, ShaderSource source = {});
    // The GL texture showing `material` under `key`, lit with `shading` (energy-normalised with
    // `normalizeEnergy`); renders it when new or changed.
    GLuint texture(std::string_view key, const Material& material, ShadingModel shading = ShadingModel::Phong,
                   bool normalizeEnergy = false);
    std::size_t size() const { return entries_.size(); }
    // How many renders so far: tests check that an unchanged material is not drawn again.
    std::size_t renders() const { return renders_; }
    // Its renderer: a map's problems it finds are the viewport's too (said once, by the viewport's).
    PhongRenderer& renderer() { return renderer_; }

private:
    struct Entry {
        std::string key;
        Material material;
        ShadingModel shading;
        bool normalizeEnergy;
        std::unique_ptr<OffscreenTarget> target;
    };
    int size_;
    PhongRenderer renderer_;
    Scene scene_; // the preview scene: a sphere with two lights
    std::vector<Light> lights_; // its lights as made (scene_'s are scaled for normalised lobes)
    // Looked up every frame for every tile: a linear search, which allocates nothing (a library
    // holds tens of materials, a scene at most kMaxMaterials).
    std::vector<Entry> entries_;
    std::size_t renders_ = 0;
};

} // namespace phong

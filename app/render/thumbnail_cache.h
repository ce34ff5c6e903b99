#pragma once
// Small rendered spheres for the preset list, one texture per distinct material, rendered on first
// request and kept. Has its own renderer (a sphere mesh) so the scene's mesh is never swapped out.
#include "offscreen_target.h"
#include "phong_renderer.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace phong {

class ThumbnailCache {
public:
    explicit ThumbnailCache(int size, ShaderSource source = {});
    // The GL texture showing `material`; renders it the first time.
    GLuint texture(const Material& material);
    std::size_t size() const { return targets_.size(); }

private:
    int size_;
    PhongRenderer renderer_;
    Scene scene_; // the preview scene: a sphere with two lights
    // Looked up every frame for every tile: a linear search by value, which allocates nothing
    // (a library holds tens of materials, not thousands).
    std::vector<std::pair<Material, std::unique_ptr<OffscreenTarget>>> targets_;
};

} // namespace phong

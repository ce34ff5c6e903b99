#pragma once
// Keeps the renderer's mesh in step with the scene's model: the mesh is loaded (through the
// cache) and uploaded only when the model source changes, never per frame.
#include "phong_renderer.h"

#include "phong/core/mesh_cache.h"

namespace phong {

class ModelUpload {
public:
    // InputError when the model cannot be loaded; the renderer keeps its current mesh then.
    void sync(PhongRenderer& renderer, MeshCache& cache, const ModelSource& model, Diagnostics* diagnostics = nullptr) {
        if (uploaded_ && model == current_) return;
        const auto mesh = cache.get(model, diagnostics);
        renderer.setMesh(*mesh, modelNormalization(model, mesh->bounds));
        current_ = model;
        uploaded_ = true;
    }
    const ModelSource& current() const { return current_; }

private:
    ModelSource current_;
    bool uploaded_ = false;
};

} // namespace phong

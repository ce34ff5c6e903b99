#pragma once
// Keeps the renderer's mesh in step with the scene's model: the mesh is loaded (through the
// cache) and uploaded only when the model source changes, never per frame. For the window, a
// large model's simplified copy (mesh_simplify.h) is made on a thread of its own and handed to
// the renderer by the first sync() after it is done.
#include "phong_renderer.h"

#include "phong/core/mesh_cache.h"
#include "phong/core/mesh_simplify.h"

#include <atomic>
#include <memory>

namespace phong {

class ModelUpload {
public:
    // With `simplifyLargeModels` (the window: drags draw the copy), models over `aboveTriangles`
    // are simplified in the background to about `targetTriangles`.
    explicit ModelUpload(bool simplifyLargeModels = false, std::size_t aboveTriangles = kSimplifyAboveTriangles,
                         std::size_t targetTriangles = kSimplifiedTriangles)
        : simplify_(simplifyLargeModels), above_(aboveTriangles), target_(targetTriangles) {}

    // InputError when the model cannot be loaded; the renderer keeps its current mesh then.
    void sync(PhongRenderer& renderer, MeshCache& cache, const ModelSource& model, Diagnostics* diagnostics = nullptr);
    const ModelSource& current() const { return current_; }
    // Whether a simplified copy is still being made (tests wait for it).
    bool simplifying() const { return job_ && !job_->done.load(); }

private:
    // Shared with its thread, which holds it until it is done: a job whose model was replaced
    // meanwhile finishes unseen, and nothing waits for it.
    struct SimplifyJob {
        std::shared_ptr<const MeshData> mesh;
        SimplifiedMesh result;
        std::atomic<bool> done{false};
    };
    void startSimplifying(std::shared_ptr<const MeshData> mesh);

    bool simplify_;
    std::size_t above_, target_;
    ModelSource current_;
    bool uploaded_ = false;
    std::shared_ptr<SimplifyJob> job_; // the current model's, until its result is handed over
};

} // namespace phong

#include "model_upload.h"

#include <thread>

namespace phong {

void ModelUpload::sync(PhongRenderer& renderer, MeshCache& cache, const ModelSource& model, Diagnostics* diagnostics) {
    if (!uploaded_ || !(model == current_)) {
        const auto mesh = cache.get(model, diagnostics);
        renderer.setMesh(*mesh, modelNormalization(model, mesh->bounds));
        current_ = model;
        uploaded_ = true;
        job_.reset();
        if (simplify_ && mesh->triangleCount() > above_) startSimplifying(mesh);
    }
    if (job_ && job_->done.load()) {
        renderer.setSimplifiedMesh(job_->result);
        job_.reset();
    }
}

void ModelUpload::startSimplifying(std::shared_ptr<const MeshData> mesh) {
    job_ = std::make_shared<SimplifyJob>();
    job_->mesh = std::move(mesh);
    std::thread([job = job_, above = above_, target = target_] {
        try {
            job->result = simplifyForInteraction(*job->mesh, above, target);
        } catch (const std::bad_alloc&) {
            job->result = {}; // no copy: drags draw the full mesh
        }
        job->mesh.reset();
        job->done.store(true);
    }).detach();
}

} // namespace phong

#include "phong/core/mesh_cache.h"

namespace phong {

std::shared_ptr<const MeshData> MeshCache::get(const ModelSource& model, Diagnostics* diagnostics) {
    if (const auto it = entries_.find(model); it != entries_.end()) return it->second;
    auto mesh = std::make_shared<const MeshData>(loadModelMesh(model, diagnostics));
    return entries_.emplace(model, std::move(mesh)).first->second;
}

const MeshData* MeshCache::find(const ModelSource& model) const {
    const auto it = entries_.find(model);
    return it == entries_.end() ? nullptr : it->second.get();
}

} // namespace phong

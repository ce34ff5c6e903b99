#include "phong/core/mesh_cache.h"

namespace phong {

std::shared_ptr<const MeshData> MeshCache::get(const ModelSource& model, Diagnostics* diagnostics) {
    if (const auto it = entries_.find(model); it != entries_.end()) return it->second.mesh;
    Entry entry;
    if (model.isObj()) {
        ObjModel obj = loadObj(model.objPath, diagnostics, model.creaseDeg);
        entry.mesh = std::make_shared<const MeshData>(std::move(obj.mesh));
        entry.materials = std::move(obj.materials);
    } else {
        entry.mesh = std::make_shared<const MeshData>(makePrimitive(model.primitive));
    }
    return entries_.emplace(model, std::move(entry)).first->second.mesh;
}

const std::vector<Material>& MeshCache::materialsOf(const ModelSource& model) const {
    static const std::vector<Material> none;
    const auto it = entries_.find(model);
    return it == entries_.end() ? none : it->second.materials;
}

} // namespace phong

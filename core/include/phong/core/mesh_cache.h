#pragma once
// Meshes by model source, loaded once: switching back to a model (undo, a session's load_model)
// reads no file again.
#include "phong/core/mesh.h"

#include <map>
#include <memory>
#include <string>

namespace phong {

class MeshCache {
public:
    // The mesh for `model`: a primitive, or the OBJ file read on first use. InputError naming the
    // file when it cannot be loaded; nothing is cached then, so a fixed file loads on the next try.
    std::shared_ptr<const MeshData> get(const ModelSource& model, Diagnostics* diagnostics = nullptr);
    // The mesh for `model` if it is loaded already, else null; reads nothing.
    const MeshData* find(const ModelSource& model) const;
    // Keeps a mesh loaded elsewhere (on a worker thread) as `model`'s.
    void put(const ModelSource& model, std::shared_ptr<const MeshData> mesh) { entries_[model] = std::move(mesh); }

private:
    // Ordered by what decides the mesh (not useMtl), so a lookup (every frame, from the panels)
    // builds no string.
    struct SourceLess {
        bool operator()(const ModelSource& a, const ModelSource& b) const {
            if (a.filePath != b.filePath) return a.filePath < b.filePath;
            if (a.creaseDeg != b.creaseDeg) return a.creaseDeg < b.creaseDeg;
            return a.isFile() ? false : a.primitive < b.primitive;
        }
    };
    std::map<ModelSource, std::shared_ptr<const MeshData>, SourceLess> entries_;
};

} // namespace phong

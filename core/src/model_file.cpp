// Which loader reads a model: the file's extension decides.
#include "phong/core/gltf.h"
#include "phong/core/mesh.h"

namespace phong {

MeshData loadModelMesh(const ModelSource& model, Diagnostics* diagnostics) {
    if (!model.isFile()) return makePrimitive(model.primitive);
    if (isGltfFile(model.filePath)) return loadGltf(model.filePath, diagnostics, GltfWarnings::Mesh).mesh;
    return loadObj(model.filePath, diagnostics, model.creaseDeg).mesh;
}

std::vector<Light> modelLights(const ModelSource& model, Diagnostics* diagnostics) {
    if (!model.isFile() || !isGltfFile(model.filePath)) return {};
    GltfModel gltf = loadGltf(model.filePath, diagnostics);
    // Normalisation scales uniformly and translates: positions move with the model, directions stay.
    const glm::mat4 toWorld = modelNormalization(model, gltf.mesh.bounds);
    for (Light& light : gltf.lights) light.position = glm::vec3(toWorld * glm::vec4(light.position, 1.0f));
    return std::move(gltf.lights);
}

} // namespace phong

// Which loader reads a model: the file's extension decides.
#include "phong/core/gltf.h"
#include "phong/core/mesh.h"

namespace phong {

MeshData loadModelMesh(const ModelSource& model, Diagnostics* diagnostics) {
    if (!model.isFile()) return makePrimitive(model.primitive);
    if (isGltfFile(model.filePath)) return loadGltf(model.filePath, diagnostics, GltfWarnings::Mesh).mesh;
    return loadObj(model.filePath, diagnostics, model.creaseDeg).mesh;
}

namespace {

// A glTF file's lights in the scene's world. Normalisation scales uniformly and translates:
// positions move with the model, directions stay.
std::vector<Light> placedLights(const ModelSource& model, GltfModel& gltf) {
    const glm::mat4 toWorld = modelNormalization(model, gltf.mesh.bounds);
    for (Light& light : gltf.lights) light.position = glm::vec3(toWorld * glm::vec4(light.position, 1.0f));
    return std::move(gltf.lights);
}

} // namespace

std::vector<Light> modelLights(const ModelSource& model, Diagnostics* diagnostics) {
    if (!model.isFile() || !isGltfFile(model.filePath)) return {};
    GltfModel gltf = loadGltf(model.filePath, diagnostics);
    return placedLights(model, gltf);
}

ModelContents loadModelContents(const ModelSource& model, Diagnostics* diagnostics) {
    if (model.isFile() && isGltfFile(model.filePath)) {
        GltfModel gltf = loadGltf(model.filePath, diagnostics, GltfWarnings::All);
        std::vector<Light> lights = placedLights(model, gltf);
        return {std::move(gltf.mesh), std::move(gltf.materials), std::move(lights)};
    }
    // An OBJ: the mesh, then the materials its MTL files hold (read from the file's structure).
    MeshData mesh = loadModelMesh(model, diagnostics);
    return {std::move(mesh), modelMaterials(model, diagnostics), {}};
}

} // namespace phong

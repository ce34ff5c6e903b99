#include "phong/core/scene_inputs.h"

#include "mtl_maps.h"
#include "obj_text.h"
#include "phong/core/diagnostics.h"
#include "phong/core/environment.h"
#include "phong/core/gltf.h"
#include "phong/core/input_file.h"
#include "phong/core/mtl.h"

#include <sys/stat.h>

namespace phong {
namespace {

// The file a map's image is read from: the glTF file that holds it, or the image itself.
std::filesystem::path imageFileOf(const TextureMap& map) {
    if (const std::optional<GltfImageReference> inside = gltfImageReference(map.path)) return inside->container;
    return map.path;
}

void addMaterialMaps(const Material& material, std::vector<std::filesystem::path>& files) {
    for (const std::optional<TextureMap>& map : material.maps.slots)
        if (map && !map->path.empty()) files.push_back(imageFileOf(*map));
}

// An OBJ's MTL libraries, found as the reader finds them, and the maps each names.
void addObjCompanions(const std::filesystem::path& model, std::vector<std::filesystem::path>& files) {
    const ObjText obj = readObjStructure(readInputFile(model, InputKind::Obj), model.string());
    for (const std::string& name : obj.materialLibraries) {
        const std::filesystem::path library = resolveTexturePath(model.parent_path(), name).path.lexically_normal();
        files.push_back(library);
        try {
            for (const Material& m : parseMtl(readInputFile(library, InputKind::Mtl), library.string())) addMaterialMaps(m, files);
        } catch (const InputError&) {
            // A library that cannot be read names nothing this run reads.
        }
    }
}

} // namespace

std::vector<std::filesystem::path> sceneInputFiles(const Scene& scene) {
    std::vector<std::filesystem::path> files;
    if (scene.model.isFile()) {
        const std::filesystem::path model = scene.model.filePath;
        files.push_back(model);
        try {
            if (isGltfFile(model)) {
                for (std::filesystem::path& f : gltfExternalFiles(model)) files.push_back(std::move(f));
            } else {
                addObjCompanions(model, files);
            }
        } catch (const InputError&) {
            // A model that cannot be read has no companions to lose.
        }
    }
    for (const auto& [id, material] : scene.materials) addMaterialMaps(material, files);
    if (!scene.environment.file.empty() && isEnvironmentImageFile(scene.environment.file)) files.push_back(scene.environment.file);
    return files;
}

std::optional<std::filesystem::path> outputIsAnInput(const std::filesystem::path& output,
                                                      std::span<const std::filesystem::path> inputs) {
    struct stat out {};
    if (output.empty() || ::stat(output.c_str(), &out) != 0) return std::nullopt; // a new file is no input
    for (const std::filesystem::path& input : inputs) {
        struct stat in {};
        if (!input.empty() && ::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            return input;
    }
    return std::nullopt;
}

void refuseOverwritingSceneInputs(std::span<const std::filesystem::path> outputs, const Scene& scene) {
    const std::vector<std::filesystem::path> inputs = sceneInputFiles(scene);
    for (const std::filesystem::path& output : outputs)
        if (const std::optional<std::filesystem::path> input = outputIsAnInput(output, inputs))
            throw InputError(quote(output.string(), 200) + " is " + quote(input->string(), 200) +
                             ", which the scene is drawn from; choose another output");
}

} // namespace phong

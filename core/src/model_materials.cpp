// The materials an OBJ model brings: its MTL files' materials and a default one for each name its
// faces use that no MTL file defines. Read from the OBJ's structure alone.
#include "obj_text.h"
#include "mtl_maps.h"
#include "phong/core/gltf.h"
#include "phong/core/input_file.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"

#include <set>

namespace phong {
namespace {

void warn(Diagnostics* diagnostics, const std::string& message) {
    if (diagnostics) diagnostics->warn(message);
}

// What a model may bring: a scene holds kMaxMaterials, and "default" takes one place unless the
// model brings its own.
struct Budget {
    std::size_t leftOut = 0;
    std::set<std::string, std::less<>> leftOutIds;
    std::string firstLeftOut, file;
    bool fits(const MaterialMap& materials) const {
        const bool hasDefault = materials.count(kDefaultMaterialId) > 0;
        return materials.size() + (hasDefault ? 0 : 1) < static_cast<std::size_t>(kMaxMaterials);
    }
};

// Adds `material` under `id` unless the id is taken or the scene would hold too many.
void add(MaterialMap& materials, const std::string& id, Material material, Budget& budget) {
    if (materials.count(id)) return;
    if (!budget.fits(materials) && id != kDefaultMaterialId) {
        if (budget.leftOut++ == 0) budget.firstLeftOut = id;
        budget.leftOutIds.insert(id);
        return;
    }
    materials.emplace(id, std::move(material));
}

// A name that is not an id itself (materialIdFromName) is said once, with the id it got.
void noteId(std::string_view name, const std::string& id, const std::string& file, Diagnostics* diagnostics) {
    if (id != name)
        warn(diagnostics, located(file, "material name " + quote(printable(name, 40)) +
                                            " is not a valid id (1 to 128 bytes of UTF-8); its id is " + quote(id)));
}

} // namespace

MaterialMap modelMaterials(const ModelSource& model, Diagnostics* diagnostics) {
    if (!model.isFile()) return {};
    if (isGltfFile(model.filePath)) return loadGltf(model.filePath, diagnostics, GltfWarnings::Materials).materials;
    const std::filesystem::path path = model.filePath;
    const ObjText obj = readObjStructure(readInputFile(path, InputKind::Obj), path.string());
    MaterialMap materials;
    Budget budget;
    // Every "mtllib" the file names, relative to its folder, found as a map's image is (Blender
    // on Windows writes "mtllib materials\\box.mtl"); one that cannot be read is a warning.
    for (const std::string& name : obj.materialLibraries) {
        const ResolvedTexture resolved = resolveTexturePath(path.parent_path(), name);
        const std::filesystem::path library = resolved.path.lexically_normal();
        if (resolved.found && !resolved.how.empty())
            warn(diagnostics, located(path.string(), "mtllib " + quote(name, 200) + " found as " + quote(library.string(), 200) +
                                                         " (" + resolved.how + ")"));
        try {
            for (Material& m : parseMtl(readInputFile(library, InputKind::Mtl), library.string(), diagnostics)) {
                const std::string id = materialIdFromName(m.name);
                if (materials.count(id)) {
                    warn(diagnostics, located(library.string(), "material " + quote(id) + " is defined again; the first is used"));
                    continue;
                }
                noteId(m.name, id, library.string(), diagnostics);
                if (budget.file.empty()) budget.file = library.string();
                add(materials, id, std::move(m), budget);
            }
        } catch (const InputError& e) {
            warn(diagnostics, std::string("material library skipped: ") + e.what());
        }
    }
    // A name the faces use that no library defines is a material too, so it can be edited.
    for (const ObjText::Group& g : obj.groups) {
        if (g.material.empty()) continue;
        const std::string id = materialIdFromName(g.material);
        if (materials.count(id) || budget.leftOutIds.count(id)) continue;
        warn(diagnostics, located(path.string(), "\"usemtl " + printable(g.material, 80) +
                                                     "\" names no material of its MTL files; it gets a default material"));
        // The default material as an MTL file would give it (K split into k and O), so it exports
        // and imports back unchanged like the others.
        const Material d;
        if (budget.file.empty()) budget.file = path.string();
        add(materials, id, materialFromReflectances(id, d.ka * d.Oa, d.kd * d.Od, d.ks * d.Os, d.n), budget);
    }
    if (budget.leftOut > 0)
        warn(diagnostics, located(budget.file, std::to_string(budget.leftOut) + " materials left out, from " +
                                                   quote(budget.firstLeftOut) + " on: a scene holds at most " +
                                                   std::to_string(kMaxMaterials) +
                                                   " materials with \"default\"; their parts get the default"));
    return materials;
}

} // namespace phong

// The materials an OBJ model brings: its MTL files' materials and a default one for each name its
// faces use that no MTL file defines. Read from the OBJ's structure alone.
#include "obj_text.h"
#include "phong/core/input_file.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"

namespace phong {
namespace {

void warn(Diagnostics* diagnostics, const std::string& message) {
    if (diagnostics) diagnostics->warn(message);
}

// Adds `material` under `id` unless the id is taken or the scene would hold too many.
void add(MaterialMap& materials, const std::string& id, Material material, const std::string& file,
         Diagnostics* diagnostics) {
    if (materials.count(id)) return;
    if (materials.size() >= static_cast<std::size_t>(kMaxMaterials)) {
        warn(diagnostics, located(file, "material " + quote(id) + " left out: a scene holds at most " +
                                            std::to_string(kMaxMaterials) + " materials; its parts get the default"));
        return;
    }
    materials.emplace(id, std::move(material));
}

} // namespace

MaterialMap modelMaterials(const ModelSource& model, Diagnostics* diagnostics) {
    if (!model.isObj()) return {};
    const std::filesystem::path path = model.objPath;
    const ObjText obj = readObjStructure(readInputFile(path, InputKind::Obj), path.string());
    MaterialMap materials;
    // Every "mtllib" the file names, relative to its folder; one that cannot be read is a warning.
    for (const std::string& name : obj.materialLibraries) {
        const std::filesystem::path library = path.parent_path() / name;
        try {
            for (Material& m : parseMtl(readInputFile(library, InputKind::Mtl), library.string(), diagnostics)) {
                const std::string id = materialIdFromName(m.name);
                if (materials.count(id)) {
                    warn(diagnostics, located(library.string(), "material " + quote(id) + " is defined again; the first is used"));
                    continue;
                }
                add(materials, id, std::move(m), library.string(), diagnostics);
            }
        } catch (const InputError& e) {
            warn(diagnostics, std::string("material library skipped: ") + e.what());
        }
    }
    // A name the faces use that no library defines is a material too, so it can be edited.
    for (const ObjText::Group& g : obj.groups) {
        if (g.material.empty()) continue;
        const std::string id = materialIdFromName(g.material);
        if (materials.count(id)) continue;
        warn(diagnostics, located(path.string(), "\"usemtl " + printable(g.material, 80) +
                                                     "\" names no material of its MTL files; it gets a default material"));
        // The default material as an MTL file would give it (K split into k and O), so it exports
        // and imports back unchanged like the others.
        const Material d;
        add(materials, id, materialFromReflectances(id, d.ka * d.Oa, d.kd * d.Od, d.ks * d.Os, d.n), path.string(), diagnostics);
    }
    return materials;
}

} // namespace phong

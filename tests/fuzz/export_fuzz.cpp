// The exports, fuzzed: a glTF file's bytes (as the gltf target reads them) become a scene, which
// is exported as a GLB and as an OBJ with its MTL, each read back by our own readers. An export
// that cannot be read back, or reads back as another model (another part, triangle or material),
// aborts: libFuzzer reports it with the input that did it. Nothing is written to disk.
#include "fuzz_input.h"
#include "phong/core/gltf.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"
#include "phong/core/obj_export.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/glm.hpp>

namespace {

using namespace phong;

[[noreturn]] void differs(const std::string& what) {
    std::fprintf(stderr, "export_fuzz: the export reads back differently: %s\n", what.c_str());
    std::abort();
}

bool near(float a, float b) { return std::fabs(a - b) <= 1e-5f * std::max(1.0f, std::max(std::fabs(a), std::fabs(b))); }
bool near(const glm::vec3& a, const glm::vec3& b) { return near(a.x, b.x) && near(a.y, b.y) && near(a.z, b.z); }

// What every reader must see again: the terms of equation (7) and which maps there are.
void expectSameMaterial(const Material& a, const Material& b, const std::string& id) {
    if (!near(a.kd * a.Od, b.kd * b.Od)) differs("material " + id + ": kd Od");
    if (!near(a.ks * a.Os, b.ks * b.Os)) differs("material " + id + ": ks Os");
    if (!near(a.ka * a.Oa, b.ka * b.Oa)) differs("material " + id + ": ka Oa");
    if (!near(a.Ke, b.Ke)) differs("material " + id + ": Ke");
    if (!near(a.n, b.n)) differs("material " + id + ": n");
    if (!near(a.d, b.d)) differs("material " + id + ": d");
    if (a.unlit != b.unlit) differs("material " + id + ": unlit");
}

// The scene opening the file gives, as sceneOf in the tests: its materials and lights, and the
// default material for parts that name none.
Scene sceneOf(const GltfModel& model, const std::string& path) {
    Scene scene;
    scene.model.filePath = path;
    scene.materials = model.materials;
    scene.materials.emplace(std::string(kDefaultMaterialId), Material{});
    scene.lights = model.lights;
    return scene;
}

std::size_t drawnTriangles(const MeshData& mesh) {
    std::size_t triangles = 0;
    for (const MeshPart& part : mesh.parts) triangles += part.indexCount / 3;
    return triangles;
}

void glbReadsBack(const Scene& scene, const MeshData& mesh) {
    const std::string where = std::string(fuzz::kNowhere) + "/export.glb";
    const std::string glb = glbBytes(exportGltf(scene, mesh, GltfContainer::Binary, "", fuzz::kNowhere));
    GltfModel back;
    try {
        Diagnostics diagnostics;
        back = parseGltf(glb, where, &diagnostics);
    } catch (const InputError& e) {
        differs(std::string("the GLB is refused: ") + e.what());
    }
    std::size_t p = 0;
    for (const MeshPart& part : mesh.parts) {
        if (part.indexCount == 0) continue; // not written: nothing to draw
        if (p >= back.mesh.parts.size()) differs("part " + part.name + " is missing");
        const MeshPart& again = back.mesh.parts[p++];
        if (again.name != part.name) differs("part " + part.name + " comes back as " + again.name);
        if (again.indexCount != part.indexCount) differs("part " + part.name + ": its triangles");
        const std::string& id = scene.materialIdForPart(part.name, part.material);
        const Scene backScene = sceneOf(back, where);
        expectSameMaterial(scene.materials.at(id), backScene.materials.at(backScene.materialIdForPart(again.name, again.material)), id);
    }
    if (p != back.mesh.parts.size()) differs("parts that were not there");
    if (back.lights.size() != scene.lights.size()) differs("the lights");
}

void objReadsBack(const Scene& scene, const MeshData& mesh) {
    const ObjExport out = exportObj(scene, mesh, "export.mtl", fuzz::kNowhere, MapFiles::Reference);
    ObjModel back;
    std::vector<Material> materials;
    try {
        Diagnostics diagnostics;
        back = parseObj(out.obj, std::string(fuzz::kNowhere) + "/export.obj", &diagnostics);
        materials = parseMtl(out.mtl, std::string(fuzz::kNowhere) + "/export.mtl", &diagnostics);
    } catch (const InputError& e) {
        differs(std::string("the OBJ or its MTL is refused: ") + e.what());
    }
    if (drawnTriangles(back.mesh) != drawnTriangles(mesh)) differs("the OBJ's triangles");
    for (const Material& m : materials)
        if (materialIdFromName(m.name).empty()) differs("an MTL material without a name");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::refuseOrAccept([&] {
        const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
        const std::string path = std::string(fuzz::kNowhere) + (glb ? "/fuzz.glb" : "/fuzz.gltf");
        GltfModel model;
        {
            Diagnostics diagnostics;
            model = parseGltf(std::string(fuzz::bytes(data, size)), path, &diagnostics);
        }
        const Scene scene = sceneOf(model, path);
        glbReadsBack(scene, model.mesh);
        objReadsBack(scene, model.mesh);
    });
}

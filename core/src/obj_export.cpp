#include "phong/core/obj_export.h"

#include "phong/core/atomic_file.h"
#include "phong/core/gltf.h"
#include "phong/core/input_file.h"
#include "phong/core/mtl.h"
#include "phong/core/reference.h"
#include "phong/core/scene_inputs.h"
#include "phong/core/texture_image.h"

#include <algorithm>
#include <glm/mat3x3.hpp>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace phong {
namespace {

// Points `map` at a file of its own when its image is inside a glTF file, and puts the image's
// bytes in `out.images` (once per image); drops the map, with a note, when they cannot be read.
void writeOutEmbeddedImage(std::optional<TextureMap>& map, const std::string& where, const std::string& mtlFile,
                           const std::filesystem::path& folder, ObjExport& out) {
    const std::optional<GltfImageReference> embedded = gltfImageReference(map->path);
    if (!embedded) return;
    for (const ExportedImage& image : out.images)
        if (image.source == map->path) {
            map->path = image.path.string();
            return;
        }
    WebImage web;
    try {
        web = webImage(map->path);
    } catch (const InputError& e) {
        out.notes.push_back(where + ": " + quote(map->path, 200) + " left out, its image cannot be read (" + e.what() + ")");
        map.reset();
        return;
    }
    const std::filesystem::path file =
        folder / (std::filesystem::path(mtlFile).stem().string() + "-" + embedded->container.stem().string() + "-image" +
                  std::to_string(embedded->index) + (web.mimeType == "image/jpeg" ? ".jpg" : ".png"));
    out.notes.push_back(where + ": " + quote(mapFileLabel(map->path), 200) +
                        " is inside a glTF file, which an MTL cannot name: written out as " + file.filename().string());
    out.images.push_back({file, map->path, std::move(web.bytes)});
    map->path = file.string();
}

// Copies `map`'s image file beside the MTL (once per image) and points the map at the copy; an
// image already in `folder` stays where it is. One that cannot be read stays referenced, with a note.
// `inputs`: every map's image the scene names; a copy never takes one's name (it would replace
// an image the scene is drawn with).
void copyImageBeside(std::optional<TextureMap>& map, const std::string& where, const std::string& mtlFile,
                     const std::filesystem::path& folder, const std::set<std::filesystem::path>& inputs, ObjExport& out) {
    const std::filesystem::path source(map->path);
    std::error_code ec;
    if (source.parent_path() == folder || std::filesystem::equivalent(source.parent_path(), folder, ec)) return;
    for (const ExportedImage& image : out.images)
        if (image.source == map->path) {
            map->path = image.path.string();
            return;
        }
    std::string bytes;
    try {
        bytes = readInputFile(source, InputKind::Texture);
    } catch (const InputError& e) {
        out.notes.push_back(where + ": " + quote(map->path, 200) + " is named where it is, it cannot be copied (" + e.what() + ")");
        return;
    }
    const std::string stem = std::filesystem::path(mtlFile).stem().string();
    std::filesystem::path file = folder / (stem + "-" + source.filename().string());
    const auto taken = [&](const std::filesystem::path& f) {
        return inputs.count(f.lexically_normal()) > 0 ||
               std::any_of(out.images.begin(), out.images.end(), [&](const ExportedImage& i) { return i.path == f; });
    };
    for (int n = 2; taken(file); ++n)
        file = folder / (stem + "-" + source.stem().string() + "-" + std::to_string(n) + source.extension().string());
    out.images.push_back({file, map->path, std::move(bytes)});
    map->path = file.string();
}

} // namespace

ObjExport exportObj(const Scene& scene, const MeshData& mesh, const std::string& mtlFile, const std::filesystem::path& folder,
                    MapFiles maps) {
    ObjExport out;
    const glm::mat4 model = scene.transform.matrix() * modelNormalization(scene.model, mesh.bounds);
    const glm::mat3 normalMatrix = normalMatrixUpToScale(model);
    std::ostringstream obj;
    obj.precision(9); // every float reads back as written
    obj << "# Exported by phong-editor: " << mesh.triangleCount() << " triangles, " << mesh.parts.size() << " parts\n";
    obj << "mtllib " << oneToken(mtlFile) << '\n';
    // Vertex colours as "v x y z r g b", sRGB, as the reader and Blender read them (the alpha
    // has no place in OBJ).
    const bool coloured = !mesh.colours.empty() && mesh.colours.size() == mesh.vertices.size();
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3 p = glm::vec3(model * glm::vec4(mesh.vertices[i].position, 1.0f));
        obj << "v " << p.x << ' ' << p.y << ' ' << p.z;
        if (coloured) {
            const glm::vec3 c = encodeOutput(OutputEncoding::Srgb, glm::vec3(mesh.colours[i]));
            obj << ' ' << c.r << ' ' << c.g << ' ' << c.b;
        }
        obj << '\n';
    }
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 n = glm::normalize(normalMatrix * v.normal);
        obj << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    }
    if (mesh.hasTexCoords)
        for (const Vertex& v : mesh.vertices) obj << "vt " << v.uv.x << ' ' << v.uv.y << '\n';

    std::set<std::filesystem::path> inputs;
    for (const auto& [id, m] : scene.materials)
        for (const auto& map : m.maps.slots)
            if (map && !gltfImageReference(map->path)) inputs.insert(std::filesystem::path(map->path).lexically_normal());
    std::map<std::string, std::string> nameOfId;
    std::set<std::string> taken;
    MaterialMap written;
    for (const MeshPart& part : mesh.parts) {
        if (part.indexCount == 0) continue;
        const std::string& id = scene.materialIdForPart(part.name, part.material);
        auto it = nameOfId.find(id);
        if (it == nameOfId.end()) {
            it = nameOfId.emplace(id, uniqueMtlName(id, taken)).first; // the usemtl and the newmtl agree
            Material m = scene.material(id);
            if (m.alphaCutoff > 0.0f)
                out.notes.push_back("material " + quote(id) + ": its alpha cutoff has no MTL statement: left out (MTL readers blend by d and map_d)");
            for (std::size_t slot = 0; slot < kMapSlotCount; ++slot) {
                std::optional<TextureMap>& map = m.maps.slots[slot];
                // OBJ has one set of texture coordinates (vt): a map on the second reads the first.
                if (map && map->texCoord != 0 && !mesh.texCoords1.empty())
                    out.notes.push_back("material " + quote(id) + ": " + std::string(kMapSlots[slot].key) +
                                        " reads the second texture coordinates (TEXCOORD_1), which OBJ cannot hold: written on the first (vt)");
                if (map) map->texCoord = 0;
                if (map) writeOutEmbeddedImage(map, "material " + quote(id), mtlFile, folder, out);
                if (map && maps == MapFiles::CopyBeside && !gltfImageReference(map->path))
                    copyImageBeside(map, "material " + quote(id), mtlFile, folder, inputs, out);
            }
            written.emplace(it->second, std::move(m));
        }
        // "o" takes the rest of the line, so names with spaces stay whole.
        obj << "o " << oneLine(part.name) << "\nusemtl " << it->second << '\n';
        for (std::uint32_t i = part.firstIndex; i < part.firstIndex + part.indexCount; i += 3) {
            obj << 'f';
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = mesh.indices[i + static_cast<std::uint32_t>(k)] + 1;
                if (mesh.hasTexCoords) obj << ' ' << v << '/' << v << '/' << v;
                else obj << ' ' << v << "//" << v;
            }
            obj << '\n';
        }
    }
    out.obj = obj.str();
    out.mtl = materialsToMtl(written, folder);
    return out;
}

std::filesystem::path objMtlPath(const std::filesystem::path& obj) {
    // mtllib splits on whitespace: "My Model.obj" names "My_Model.mtl".
    return obj.parent_path() / (oneToken(obj.stem().string()) + ".mtl");
}

std::vector<std::string> writeObj(const Scene& scene, const MeshData& mesh, const std::filesystem::path& path, MapFiles maps) {
    const std::filesystem::path mtl = objMtlPath(path);
    const ObjExport out = exportObj(scene, mesh, mtl.filename().string(), std::filesystem::absolute(path).parent_path(), maps);
    // All of them or none: a full disk part way leaves the old set, never an old OBJ with a new
    // MTL. The images first, then the MTL that names them, then the OBJ that names the MTL.
    std::vector<FileContents> files;
    for (const ExportedImage& image : out.images) files.push_back({image.path, image.bytes});
    files.push_back({mtl, out.mtl});
    files.push_back({path, out.obj});
    // None may replace a file the scene is drawn from (the model's MTL, its textures).
    std::vector<std::filesystem::path> outputs;
    for (const FileContents& f : files) outputs.push_back(f.path);
    refuseOverwritingSceneInputs(outputs, scene);
    writeFilesTogether(files);
    return out.notes;
}

} // namespace phong

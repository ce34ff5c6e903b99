#include "memory_stream.h"
#include "mtl_material.h"
#include "obj_check.h"
#include "position_weld.h"
#include "phong/core/input_file.h"
#include "phong/core/mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <glm/geometric.hpp>
#include <sstream>
#include <tiny_obj_loader.h>
#include <unordered_map>

namespace phong {
namespace {

// One corner of a triangle as the file describes it.
struct Corner {
    std::uint32_t position;   // index into attrib.vertices / 3
    int normal;               // index into attrib.normals / 3, or -1
    std::int64_t smoothGroup; // for generated normals: which corners may share a normal
};

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)); }

struct KeyHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::int64_t>& k) const {
        return mix(k.first, static_cast<std::uint64_t>(k.second));
    }
};

glm::vec3 positionAt(const tinyobj::attrib_t& a, std::uint32_t i) {
    return {a.vertices[3 * i], a.vertices[3 * i + 1], a.vertices[3 * i + 2]};
}

// Reads each `mtllib` through readInputFile, so an MTL that is a FIFO or a device is refused
// (with a warning, as a missing one is) instead of blocking the load.
class CappedMaterialReader : public tinyobj::MaterialReader {
public:
    explicit CappedMaterialReader(std::filesystem::path folder) : folder_(std::move(folder)) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warning, std::string* error) override {
        std::string text;
        try {
            text = readInputFile(folder_ / name, InputKind::Mtl);
        } catch (const InputError& e) {
            if (warning) *warning += std::string("material library skipped: ") + e.what() + "\n";
            return false;
        }
        MemoryStream in(text);
        tinyobj::LoadMtl(names, materials, &in, warning, error);
        return true;
    }

private:
    std::filesystem::path folder_;
};

} // namespace

ObjModel loadObj(const std::filesystem::path& path, Diagnostics* diagnostics) {
    return parseObj(readInputFile(path, InputKind::Obj), path, diagnostics);
}

ObjModel parseObj(std::string_view text, const std::filesystem::path& path, Diagnostics* diagnostics) {
    const std::string file = path.string();
    const ObjCounts counts = checkObjText(text, file);

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    MemoryStream in(text);
    CappedMaterialReader materialReader(path.parent_path());
    const bool parsed = tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &in, &materialReader,
                                         /*triangulate=*/true, /*default_vcols_fallback=*/false);
    if (!parsed) {
        while (!error.empty() && error.back() == '\n') error.pop_back();
        throw InputError(located(file, error.empty() ? "cannot be parsed" : error));
    }
    if (diagnostics) {
        std::istringstream lines(warning + error);
        for (std::string line; std::getline(lines, line);)
            if (!line.empty()) diagnostics->warn(located(file, printable(line, 300)));
    }
    const std::size_t positionCount = attrib.vertices.size() / 3;
    const std::size_t normalCount = attrib.normals.size() / 3;

    ObjModel model;
    model.positionCount = counts.positions;
    model.normalCount = counts.normals;
    model.faceCount = counts.faces;
    for (const tinyobj::material_t& m : materials) model.materials.push_back(materialFromMtl(m, file, diagnostics));

    // Gather triangle corners; the checker has vetted indices, this re-checks what tinyobj produced.
    std::vector<Corner> corners;
    for (const tinyobj::shape_t& shape : shapes) {
        if (shape.mesh.indices.empty()) continue;
        model.objects.push_back(shape.name);
        const bool anySmoothing = counts.hasSmoothingStatements;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            if (shape.mesh.num_face_vertices[f] != 3) throw InputError(located(file, "a face was not triangulated"));
            const unsigned group = f < shape.mesh.smoothing_group_ids.size() ? shape.mesh.smoothing_group_ids[f] : 0u;
            // Without any "s" statement everything is smooth; with them, "s off" (0) faces are flat.
            const std::int64_t smooth =
                !anySmoothing ? 1 : group != 0 ? static_cast<std::int64_t>(group)
                                               : -1 - static_cast<std::int64_t>(corners.size() / 3);
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& idx = shape.mesh.indices[3 * f + static_cast<std::size_t>(k)];
                if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= positionCount)
                    throw InputError(located(file, "vertex index out of range"));
                int normal = idx.normal_index;
                if (normal >= 0 && static_cast<std::size_t>(normal) >= normalCount)
                    throw InputError(located(file, "normal index out of range"));
                corners.push_back({static_cast<std::uint32_t>(idx.vertex_index), normal, smooth});
            }
        }
    }
    if (corners.empty()) throw InputError(located(file, "no faces: nothing to draw"));

    // Generated normals: angle-weighted sums per (welded position, smoothing group).
    const std::vector<std::uint32_t> weld =
        weldExactPositions(positionCount, [&](std::uint32_t i) { return positionAt(attrib, i); });
    using Key = std::pair<std::uint64_t, std::int64_t>;
    std::unordered_map<Key, glm::vec3, KeyHash> generated;
    for (std::size_t t = 0; t < corners.size(); t += 3) {
        const glm::vec3 p[3] = {positionAt(attrib, corners[t].position), positionAt(attrib, corners[t + 1].position),
                                positionAt(attrib, corners[t + 2].position)};
        const glm::vec3 faceNormal = glm::cross(p[1] - p[0], p[2] - p[0]);
        const float length = glm::length(faceNormal);
        if (!(length > 0.0f)) continue; // degenerate: contributes nothing
        for (int k = 0; k < 3; ++k) {
            const Corner& c = corners[t + static_cast<std::size_t>(k)];
            if (c.normal >= 0) continue;
            const glm::vec3 e1 = glm::normalize(p[(k + 1) % 3] - p[k]), e2 = glm::normalize(p[(k + 2) % 3] - p[k]);
            const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            generated[{weld[c.position], c.smoothGroup}] += faceNormal / length * angle;
        }
    }

    // Unique output vertices: (position, file normal) or (welded position, smoothing group).
    std::unordered_map<Key, std::uint32_t, KeyHash> vertexOf;
    MeshData& mesh = model.mesh;
    mesh.indices.reserve(corners.size());
    for (const Corner& c : corners) {
        const bool fromFile = c.normal >= 0;
        const Key key = fromFile ? Key{c.position, -1 - static_cast<std::int64_t>(c.normal)}
                                 : Key{static_cast<std::uint64_t>(weld[c.position]) | (1ull << 40), c.smoothGroup};
        auto [it, inserted] = vertexOf.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
            glm::vec3 n = fromFile ? glm::vec3(attrib.normals[3 * c.normal], attrib.normals[3 * c.normal + 1],
                                               attrib.normals[3 * c.normal + 2])
                                   : generated[{weld[c.position], c.smoothGroup}];
            model.normalsGenerated = model.normalsGenerated || !fromFile;
            const float length = glm::length(n);
            n = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0, 0, 1);
            mesh.vertices.push_back({positionAt(attrib, c.position), n});
        }
        mesh.indices.push_back(it->second);
    }
    mesh.bounds = computeBounds(mesh.vertices);
    mesh.closedOutward = isClosedOutward(mesh);
    return model;
}

} // namespace phong

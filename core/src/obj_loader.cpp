// OBJ files into meshes: the text read once (obj_text), polygons triangulated in their own plane
// (polygon_triangulation), normals from the file or generated with a crease angle, the MTL files
// read through readInputFile.
#include "obj_text.h"
#include "vertex_cache.h"
#include "polygon_triangulation.h"
#include "position_weld.h"
#include "phong/core/input_file.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <unordered_map>

namespace phong {
namespace {

struct Triangles {
    std::vector<std::uint32_t> corners; // three global corner indices per triangle
    std::vector<std::uint32_t> face;    // the face each triangle came from
};

// Triangles of every face, and each face's unit normal (zero for a degenerate one).
Triangles triangulateFaces(const ObjText& obj, const std::string& file, std::vector<glm::vec3>& faceNormals,
                           Diagnostics* diagnostics) {
    Triangles out;
    std::size_t expected = 0;
    for (const ObjText::Face& f : obj.faces) expected += f.cornerCount - 2;
    out.corners.reserve(expected * 3);
    out.face.reserve(expected);
    faceNormals.resize(obj.faces.size());
    std::vector<glm::dvec3> points;
    std::vector<std::uint32_t> local;
    TriangulationScratch scratch;
    std::size_t fanned = 0;
    std::uint32_t firstFannedLine = 0, firstFannedSize = 0;
    for (std::uint32_t fi = 0; fi < obj.faces.size(); ++fi) {
        const ObjText::Face& f = obj.faces[fi];
        points.clear();
        for (std::uint32_t k = 0; k < f.cornerCount; ++k)
            points.push_back(glm::dvec3(obj.positions[obj.corners[f.firstCorner + k].position]));
        const glm::dvec3 n = newellNormal(points);
        const double length = glm::length(n);
        faceNormals[fi] = length > 0.0 && std::isfinite(length) ? glm::vec3(n / length) : glm::vec3(0.0f);
        local.clear();
        if (triangulatePolygon(points, local, scratch) == Triangulation::Fanned && f.cornerCount > 3) {
            if (fanned++ == 0) firstFannedLine = f.line, firstFannedSize = f.cornerCount;
        }
        for (const std::uint32_t k : local) out.corners.push_back(f.firstCorner + k);
        for (std::size_t t = 0; t < local.size() / 3; ++t) out.face.push_back(fi);
    }
    if (fanned > 0 && diagnostics)
        diagnostics->warn(file + ":" + std::to_string(firstFannedLine) + ": a polygon of " + std::to_string(firstFannedSize) +
                          " vertices crosses itself (or has no area) and was fanned from its first vertex" +
                          (fanned > 1 ? " (" + std::to_string(fanned) + " such polygons)" : std::string()));
    return out;
}

// The polygon's interior angle at p, between its edges to `next` and `previous`: more than 180
// degrees at a reflex corner of a concave polygon (`normal` says which side is inside).
float interiorAngle(glm::vec3 p, glm::vec3 next, glm::vec3 previous, glm::vec3 normal) {
    const glm::dvec3 e1 = glm::dvec3(next) - glm::dvec3(p), e2 = glm::dvec3(previous) - glm::dvec3(p);
    const double l1 = glm::length(e1), l2 = glm::length(e2);
    if (!(l1 > 0.0) || !(l2 > 0.0)) return 0.0f; // a repeated vertex: no corner
    const double angle = std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0, 1.0));
    const bool reflex = glm::dot(glm::cross(e1, e2), glm::dvec3(normal)) < 0.0;
    return static_cast<float>(reflex ? 2.0 * 3.14159265358979323846 - angle : angle);
}

// One face meeting a welded vertex, with the angle it has there (summed over its triangles).
struct Incidence {
    std::uint32_t face;
    float angle;
    std::uint32_t vertex = 0; // the output vertex, with this face's generated normal here
};

ObjModel buildModel(const ObjText& obj, const std::filesystem::path& path, Diagnostics* diagnostics, float creaseDeg);

// Reorders the triangles so each part's are contiguous (parts in the order the file first uses
// them, triangles in file order within each) and names the parts.
void orderIntoParts(const ObjText& obj, const std::vector<std::uint32_t>& triangleFace, const std::filesystem::path& path,
                    MeshData& mesh) {
    // One part per distinct (object, material): a group that comes back later joins its part.
    std::vector<std::uint32_t> partOfGroup(obj.groups.size());
    std::vector<std::pair<std::string, std::string>> keys; // (object, material) of each part
    for (std::size_t g = 0; g < obj.groups.size(); ++g) {
        const std::pair<std::string, std::string> key{obj.groups[g].object, obj.groups[g].material};
        const auto it = std::find(keys.begin(), keys.end(), key);
        partOfGroup[g] = static_cast<std::uint32_t>(it - keys.begin());
        if (it == keys.end()) keys.push_back(key);
    }
    const std::size_t triangleCount = triangleFace.size();
    std::vector<std::uint32_t> partOfTriangle(triangleCount);
    std::vector<std::uint32_t> count(keys.size() + 1, 0);
    for (std::size_t t = 0; t < triangleCount; ++t) {
        partOfTriangle[t] = partOfGroup[obj.faces[triangleFace[t]].group];
        ++count[partOfTriangle[t] + 1];
    }
    for (std::size_t p = 1; p < count.size(); ++p) count[p] += count[p - 1];
    if (keys.size() > 1) { // a counting sort, stable: each part keeps the file's triangle order
        std::vector<std::uint32_t> sorted(mesh.indices.size());
        std::vector<std::uint32_t> next(count.begin(), count.end() - 1);
        for (std::size_t t = 0; t < triangleCount; ++t) {
            const std::uint32_t at = next[partOfTriangle[t]]++;
            std::copy_n(mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t), 3,
                        sorted.begin() + static_cast<std::ptrdiff_t>(3 * at));
        }
        mesh.indices = std::move(sorted);
    }
    // Each part's triangles in an order that reuses cached vertices (about a third faster to draw
    // on llvmpipe than a shuffled order; see vertex_cache.h).
    for (std::size_t p = 0; p + 1 < count.size(); ++p)
        optimizeVertexCacheOrder(std::span(mesh.indices).subspan(3 * count[p], 3 * (count[p + 1] - count[p])),
                                 mesh.vertices.size());
    // Names a user can tell apart: the object's name, with its material where the object has
    // several; the file's name for faces outside any object.
    const std::string stem = path.stem().string().empty() ? std::string("model") : path.stem().string();
    std::vector<std::string> used;
    for (std::size_t p = 0; p < keys.size(); ++p) {
        const std::string& object = keys[p].first; // (named, not bound: a lambda below captures it)
        const std::string& material = keys[p].second;
        const bool several = std::count_if(keys.begin(), keys.end(), [&](const auto& k) { return k.first == object; }) > 1;
        std::string name = object.empty() ? stem : object;
        if (several && !material.empty()) name += " (" + material + ")";
        name = materialIdFromName(name);
        const std::string base = name;
        for (int i = 2; std::find(used.begin(), used.end(), name) != used.end(); ++i) name = base + " " + std::to_string(i);
        used.push_back(name);
        const std::uint32_t triangles = count[p + 1] - count[p];
        if (triangles == 0) continue; // a group whose faces were all degenerate
        mesh.parts.push_back(MeshPart{name, material.empty() ? std::string() : materialIdFromName(material), 3 * count[p],
                                      3 * triangles});
    }
}


} // namespace

ObjModel loadObj(const std::filesystem::path& path, Diagnostics* diagnostics, float creaseDeg) {
    ObjText obj;
    { // the text goes before the mesh is built: a 150 MiB scan need not be held twice
        const std::string text = readInputFile(path, InputKind::Obj);
        obj = readObjText(text, path.string(), diagnostics);
    }
    return buildModel(obj, path, diagnostics, creaseDeg);
}

ObjModel parseObj(std::string_view text, const std::filesystem::path& path, Diagnostics* diagnostics, float creaseDeg) {
    return buildModel(readObjText(text, path.string(), diagnostics), path, diagnostics, creaseDeg);
}

namespace {

ObjModel buildModel(const ObjText& obj, const std::filesystem::path& path, Diagnostics* diagnostics, float creaseDeg) {
    const std::string file = path.string();

    ObjModel model;
    model.positionCount = obj.positions.size();
    model.normalCount = obj.normals.size();
    model.faceCount = obj.faces.size();
    for (const ObjText::Group& g : obj.groups)
        if (std::find(model.objects.begin(), model.objects.end(), g.object) == model.objects.end())
            model.objects.push_back(g.object);

    std::vector<glm::vec3> faceNormals;
    const Triangles triangles = triangulateFaces(obj, file, faceNormals, diagnostics);
    const std::size_t cornerCount = triangles.corners.size();
    model.normalsGenerated = false;

    // Generated normals: at each welded position, each face's normal is the angle-weighted mean
    // of the faces there in its smoothing group whose normals are within the crease angle of its
    // own. "s off" faces, and edges sharper than the crease, stay hard. One incidence per face
    // corner (not per triangle corner), weighted by the polygon's interior angle there.
    const std::vector<std::uint32_t> weld =
        weldExactPositions(obj.positions.size(), [&](std::uint32_t i) { return obj.positions[i]; });
    std::vector<std::uint32_t> start(obj.positions.size() + 1, 0); // incidences per welded vertex, CSR
    for (const ObjText::Face& f : obj.faces)
        if (obj.corners[f.firstCorner].normal < 0) // a face's corners all have file normals, or none
            for (std::uint32_t k = 0; k < f.cornerCount; ++k) ++start[weld[obj.corners[f.firstCorner + k].position] + 1];
    for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
    std::vector<Incidence> incidences(start.back());
    std::vector<std::uint32_t> used(obj.positions.size(), 0);                // incidences filled per vertex
    std::vector<std::uint32_t> incidenceOfCorner(obj.corners.size(), 0);   // face corner -> its incidence
    for (std::uint32_t fi = 0; fi < obj.faces.size(); ++fi) {
        const ObjText::Face& f = obj.faces[fi];
        if (obj.corners[f.firstCorner].normal >= 0) continue;
        for (std::uint32_t k = 0; k < f.cornerCount; ++k) {
            const std::uint32_t corner = f.firstCorner + k;
            const auto at = [&](std::uint32_t i) { return obj.positions[obj.corners[f.firstCorner + i % f.cornerCount].position]; };
            const float angle = interiorAngle(at(k), at(k + 1), at(k + f.cornerCount - 1), faceNormals[fi]);
            const std::uint32_t v = weld[obj.corners[corner].position];
            // A polygon that repeats a position meets it once: its angles there add up.
            std::uint32_t found = start[v] + used[v];
            for (std::uint32_t i = start[v] + used[v]; i-- > start[v];)
                if (incidences[i].face == fi) {
                    found = i;
                    break;
                }
            if (found == start[v] + used[v]) incidences[start[v] + used[v]++] = Incidence{fi, 0.0f};
            incidences[found].angle += angle;
            incidenceOfCorner[corner] = found;
        }
    }
    const float cosCrease = std::cos(glm::radians(std::clamp(creaseDeg, 0.0f, 180.0f)));
    MeshData& mesh = model.mesh;
    mesh.vertices.reserve(obj.positions.size());
    for (std::size_t v = 0; v < obj.positions.size(); ++v) {
        const std::uint32_t begin = start[v], end = start[v] + used[v];
        for (std::uint32_t i = begin; i < end; ++i) {
            Incidence& a = incidences[i];
            const glm::vec3 na = faceNormals[a.face];
            const std::int32_t group = obj.faces[a.face].smoothingGroup;
            glm::vec3 sum(0.0f);
            if (group == 0) {
                sum = na;
            } else {
                for (std::uint32_t j = begin; j < end; ++j) {
                    const Incidence& b = incidences[j];
                    const glm::vec3 nb = faceNormals[b.face];
                    if (obj.faces[b.face].smoothingGroup == group && glm::dot(na, nb) >= cosCrease) sum += b.angle * nb;
                }
            }
            const float length = glm::length(sum);
            const glm::vec3 normal =
                length > 0.0f && std::isfinite(length) ? sum / length : (glm::dot(na, na) > 0.0f ? na : glm::vec3(0, 0, 1));
            // Faces that agree at this vertex share one output vertex.
            a.vertex = static_cast<std::uint32_t>(mesh.vertices.size());
            for (std::uint32_t j = begin; j < i; ++j)
                if (mesh.vertices[incidences[j].vertex].normal == normal) {
                    a.vertex = incidences[j].vertex;
                    break;
                }
            if (a.vertex == mesh.vertices.size()) mesh.vertices.push_back({obj.positions[v], normal});
        }
    }
    model.normalsGenerated = !incidences.empty();

    // File normals: one output vertex per (position, normal) pair.
    std::unordered_map<std::uint64_t, std::uint32_t> fromFile;
    mesh.indices.resize(cornerCount);
    for (std::size_t c = 0; c < cornerCount; ++c) {
        const ObjText::Corner& corner = obj.corners[triangles.corners[c]];
        if (corner.normal < 0) {
            mesh.indices[c] = incidences[incidenceOfCorner[triangles.corners[c]]].vertex;
            continue;
        }
        const std::uint64_t key = (std::uint64_t(corner.position) << 32) | std::uint32_t(corner.normal);
        const auto [it, inserted] = fromFile.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
            glm::vec3 n = obj.normals[static_cast<std::size_t>(corner.normal)];
            const float length = glm::length(n);
            n = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0, 0, 1);
            mesh.vertices.push_back({obj.positions[corner.position], n});
        }
        mesh.indices[c] = it->second;
    }
    orderIntoParts(obj, triangles.face, path, mesh);
    mesh.bounds = computeBounds(mesh.vertices);
    mesh.closedOutward = isClosedOutward(mesh);
    return model;
}

} // namespace
} // namespace phong

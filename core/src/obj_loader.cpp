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
#include <array>
#include <span>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <map>
#include <set>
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

// A normal's bits, for finding equal normals (+0 and -0 are the same normal).
std::array<std::uint32_t, 3> normalKey(glm::vec3 n) {
    std::array<std::uint32_t, 3> key{};
    for (int i = 0; i < 3; ++i) {
        const float c = n[i] == 0.0f ? 0.0f : n[i];
        std::memcpy(&key[i], &c, sizeof c);
    }
    return key;
}

struct NormalKeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const {
        return (std::size_t(k[0]) * 0x9E3779B97F4A7C15ull) ^ (std::size_t(k[1]) * 0xC2B2AE3D27D4EB4Full) ^ k[2];
    }
};

// The generated normal of each face meeting one welded vertex: the angle-weighted mean of the
// faces there in its smoothing group whose normals are within the crease angle of its own.
// Faces are first merged by (group, face normal), so a vertex where many faces agree (a fan in a
// plane, a face repeated 100,000 times) costs one comparison per distinct normal; a vertex with
// more than kMaxDistinct distinct normals has them merged by direction into cells of about 3
// degrees (an octahedral grid), which keeps the pairwise comparison bounded.
class GeneratedNormals {
public:
    explicit GeneratedNormals(float cosCrease) : cosCrease_(cosCrease) {}

    std::vector<glm::vec3> normal; // per incidence passed to at()
    std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, NormalKeyHash> vertexOf; // scratch for the caller

    void at(std::span<const Incidence> here, const std::vector<glm::vec3>& faceNormals,
            const std::vector<ObjText::Face>& faces) {
        normal.resize(here.size());
        distinct_.clear();
        index_.clear();
        classOf_.resize(here.size());
        const bool coarse = here.size() > kMaxDistinct && countDistinct(here, faceNormals, faces) > kMaxDistinct;
        for (std::size_t i = 0; i < here.size(); ++i) {
            const glm::vec3 n = faceNormals[here[i].face];
            const std::int32_t group = faces[here[i].face].smoothingGroup;
            Key key{group, coarse ? cellKey(n) : normalKey(n)};
            const auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(distinct_.size()));
            if (inserted) distinct_.push_back(Class{group, n, glm::vec3(0.0f)});
            distinct_[it->second].weighted += here[i].angle * n;
            classOf_[i] = it->second;
        }
        for (Class& a : distinct_) {
            glm::vec3 sum(0.0f);
            if (a.group == 0) {
                sum = a.normal;
            } else {
                for (const Class& b : distinct_)
                    if (b.group == a.group && glm::dot(a.normal, b.normal) >= cosCrease_) sum += b.weighted;
            }
            const float length = glm::length(sum);
            a.result = length > 0.0f && std::isfinite(length) ? sum / length
                                                               : (glm::dot(a.normal, a.normal) > 0.0f ? a.normal : glm::vec3(0, 0, 1));
        }
        for (std::size_t i = 0; i < here.size(); ++i) normal[i] = distinct_[classOf_[i]].result;
    }

private:
    static constexpr std::size_t kMaxDistinct = 1024;
    static constexpr float kCells = 48.0f; // per octahedral half-axis: cells of about 90/48 degrees
    struct Key {
        std::int32_t group;
        std::array<std::uint32_t, 3> normal;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const { return NormalKeyHash{}(k.normal) ^ (std::size_t(k.group) << 1); }
    };
    struct Class {
        std::int32_t group;
        glm::vec3 normal;   // the first face's normal: the class's direction
        glm::vec3 weighted; // sum of angle * normal over its faces
        glm::vec3 result{0.0f};
    };

    std::size_t countDistinct(std::span<const Incidence> here, const std::vector<glm::vec3>& faceNormals,
                              const std::vector<ObjText::Face>& faces) {
        for (const Incidence& i : here) {
            index_.try_emplace(Key{faces[i.face].smoothingGroup, normalKey(faceNormals[i.face])}, 0u);
            if (index_.size() > kMaxDistinct) break;
        }
        const std::size_t count = index_.size();
        index_.clear();
        return count;
    }

    // The octahedral cell of a direction, as a key.
    static std::array<std::uint32_t, 3> cellKey(glm::vec3 n) {
        const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
        if (!(l1 > 0.0f)) return {0, 0, 0};
        const glm::vec3 o = n / l1;
        const auto q = [](float c) { return static_cast<std::uint32_t>(std::lround((c + 1.0f) * kCells)); };
        return {q(o.x), q(o.y), o.z < 0.0f ? 1u : 0u};
    }

    float cosCrease_;
    std::vector<Class> distinct_;
    std::vector<std::uint32_t> classOf_;
    std::unordered_map<Key, std::uint32_t, KeyHash> index_;
};

// Reorders the triangles so each part's are contiguous (parts in the order the file first uses
// them, triangles in file order within each) and names the parts.
void orderIntoParts(const ObjText& obj, const std::vector<std::uint32_t>& triangleFace, const std::filesystem::path& path,
                    MeshData& mesh) {
    // One part per distinct (object, material): a group that comes back later joins its part.
    std::vector<std::uint32_t> partOfGroup(obj.groups.size());
    std::vector<std::pair<std::string, std::string>> keys; // (object, material) of each part
    std::map<std::pair<std::string, std::string>, std::uint32_t> partOfKey;
    std::map<std::string, std::uint32_t, std::less<>> partsOfObject;
    for (std::size_t g = 0; g < obj.groups.size(); ++g) {
        std::pair<std::string, std::string> key{obj.groups[g].object, obj.groups[g].material};
        const auto [it, inserted] = partOfKey.try_emplace(key, static_cast<std::uint32_t>(keys.size()));
        partOfGroup[g] = it->second;
        if (inserted) {
            ++partsOfObject[key.first];
            keys.push_back(std::move(key));
        }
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
    std::set<std::string, std::less<>> used;
    std::map<std::string, int, std::less<>> nextSuffix; // per base name: the number to try next
    for (std::size_t p = 0; p < keys.size(); ++p) {
        const std::string& object = keys[p].first;
        const std::string& material = keys[p].second;
        const bool several = partsOfObject.find(object)->second > 1;
        std::string name = object.empty() ? stem : object;
        if (several && !material.empty()) name += " (" + material + ")";
        name = materialIdFromName(name);
        if (!used.insert(name).second) {
            const std::string base = name;
            int& i = nextSuffix.try_emplace(base, 2).first->second;
            do name = base + " " + std::to_string(i++);
            while (!used.insert(name).second);
        }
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

// Texture coordinates: each triangle corner's vertex becomes its (position, normal) vertex with the
// corner's own texture coordinates; corners that agree on all three share one vertex, so welding
// stays exact and a UV seam stays two vertices. A corner without (or with a dangling) vt gets (0, 0).
void addTexcoords(const ObjText& obj, const std::vector<std::uint32_t>& corners, MeshData& mesh) {
    std::unordered_map<std::uint64_t, std::uint32_t> vertexOf;
    vertexOf.reserve(mesh.vertices.size() * 2);
    std::vector<Vertex> vertices;
    vertices.reserve(mesh.vertices.size() + mesh.vertices.size() / 4);
    std::vector<glm::vec4> colours; // the vertex colours follow their vertices
    colours.reserve(mesh.colours.empty() ? 0 : vertices.capacity());
    for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
        const std::int32_t t = obj.corners[corners[c]].texcoord;
        const std::uint64_t key = (std::uint64_t(mesh.indices[c]) << 32) | std::uint32_t(t + 1);
        const auto [it, inserted] = vertexOf.try_emplace(key, static_cast<std::uint32_t>(vertices.size()));
        if (inserted) {
            Vertex v = mesh.vertices[mesh.indices[c]];
            if (t >= 0) v.uv = obj.texcoords[static_cast<std::size_t>(t)];
            vertices.push_back(v);
            if (!mesh.colours.empty()) colours.push_back(mesh.colours[mesh.indices[c]]);
        }
        mesh.indices[c] = it->second;
    }
    mesh.vertices = std::move(vertices);
    if (!mesh.colours.empty()) mesh.colours = std::move(colours);
    mesh.hasTexCoords = true;
}

ObjModel buildModel(const ObjText& obj, const std::filesystem::path& path, Diagnostics* diagnostics, float creaseDeg) {
    const std::string file = path.string();

    ObjModel model;
    model.positionCount = obj.positions.size();
    model.normalCount = obj.normals.size();
    model.texcoordCount = obj.texcoords.size();
    model.faceCount = obj.faces.size();
    std::set<std::string_view> objectsSeen;
    for (const ObjText::Group& g : obj.groups)
        if (objectsSeen.insert(g.object).second) model.objects.push_back(g.object);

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
            // A polygon that repeats a position meets it once: its angles there add up. Faces come
            // in order, so this face's incidence at v, if it has one, is the last one filled.
            std::uint32_t found = start[v] + used[v];
            if (used[v] > 0 && incidences[found - 1].face == fi) --found;
            if (found == start[v] + used[v]) incidences[start[v] + used[v]++] = Incidence{fi, 0.0f};
            incidences[found].angle += angle;
            incidenceOfCorner[corner] = found;
        }
    }
    const float cosCrease = std::cos(glm::radians(std::clamp(creaseDeg, 0.0f, 180.0f)));
    MeshData& mesh = model.mesh;
    mesh.vertices.reserve(obj.positions.size());
    GeneratedNormals generated(cosCrease);
    for (std::size_t v = 0; v < obj.positions.size(); ++v) {
        const std::span<Incidence> here(incidences.data() + start[v], used[v]);
        if (here.empty()) continue;
        generated.at(here, faceNormals, obj.faces);
        // Faces that agree at this vertex share one output vertex.
        generated.vertexOf.clear();
        for (std::size_t i = 0; i < here.size(); ++i) {
            const glm::vec3 normal = generated.normal[i];
            const auto [it, inserted] =
                generated.vertexOf.try_emplace(normalKey(normal), static_cast<std::uint32_t>(mesh.vertices.size()));
            if (inserted) {
                mesh.vertices.push_back({obj.positions[v], normal});
                if (!obj.colours.empty()) mesh.colours.emplace_back(obj.colours[v], 1.0f);
            }
            here[i].vertex = it->second;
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
            if (!obj.colours.empty()) mesh.colours.emplace_back(obj.colours[corner.position], 1.0f);
        }
        mesh.indices[c] = it->second;
    }
    if (!obj.texcoords.empty()) addTexcoords(obj, triangles.corners, mesh);
    orderIntoParts(obj, triangles.face, path, mesh);
    mesh.bounds = computeBounds(mesh.vertices);
    mesh.closedOutward = isClosedOutward(mesh);
    if (mesh.hasTexCoords) mesh.tangents = computeTangents(mesh);
    return model;
}

} // namespace
} // namespace phong

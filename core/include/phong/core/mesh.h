#pragma once
// Triangle meshes on the CPU: the built-in primitives and OBJ files, ready for upload.
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"
#include "phong/core/scene.h"

#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;         // unit length
    glm::vec2 uv{0.0f, 0.0f}; // texture coordinates: OBJ's vt (v up), or the primitive's own
};

// The most vertices a model may have once read (about 640 MB of them): a glTF file's nodes can
// place one mesh many times, so its size says little about what it becomes.
inline constexpr std::uint64_t kMaxModelVertices = 20'000'000;

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return (min + max) * 0.5f; }
    float radius() const; // of the bounding sphere around center()
};

// A run of triangles drawn with one material: for an OBJ, the faces of one "o"/"g" name that
// name one "usemtl" material; a primitive is one part.
struct MeshPart {
    std::string name;     // unique in the model: "tall_block", "Cone (Green)", "sphere"
    std::string material; // the material id its faces name; empty when they name none
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
    bool operator==(const MeshPart&) const = default;
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // three per triangle, counter-clockwise when seen from outside
    std::vector<MeshPart> parts;        // cover `indices` in order, each range a multiple of 3
    Bounds bounds;
    // Closed (every edge shared by exactly two triangles, positions compared exactly), wound
    // consistently and counter-clockwise seen from outside: its back faces can never be seen.
    bool closedOutward = false;
    // The vertices carry texture coordinates (an OBJ with vt, every primitive): maps can be drawn.
    bool hasTexCoords = false;
    // With texture coordinates, each vertex's tangent frame (computeTangents): xyz the unit
    // tangent along u, w the bitangent's sign. What bump and normal maps are applied in.
    std::vector<glm::vec4> tangents;
    // Each vertex's colour (glTF's COLOR_0), linear RGB in [0,1] and alpha, or empty when the model
    // has none. It multiplies the surface colours Od and Oa (glTF: the base colour, which is the
    // ambient's too), per fragment, as a map does; a vertex without one in a model that has some
    // is white. Its alpha multiplies the opacity, d map_d (a part whose alpha is below 1 anywhere
    // is drawn blended, or cut by its material's alpha cutoff); the glTF reader keeps 1 under
    // alphaMode OPAQUE, which ignores it.
    std::vector<glm::vec4> colours;
    // Each vertex's second texture coordinates (glTF's TEXCOORD_1, v up as Vertex::uv), for the
    // maps whose texCoord is 1; empty when the model has one set, which is then both. A vertex
    // without a second set of its own in a model that has some holds its first.
    std::vector<glm::vec2> texCoords1;
    // The vertex's texture coordinates, both sets (texture_map.h's TexCoordSets).
    TexCoordSets texCoordSetsOf(std::uint32_t vertex) const {
        const glm::vec2 first = vertices[vertex].uv;
        return {first, texCoords1.size() == vertices.size() ? texCoords1[vertex] : first};
    }

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Computes MeshData::closedOutward.
bool isClosedOutward(const MeshData& mesh);

Bounds computeBounds(const std::vector<Vertex>& vertices);

// The tangent frame of every vertex from the texture coordinates, in MikkTSpace's convention
// (tangent along increasing u orthogonal to the normal, w = the sign of the bitangent
// B = w cross(N, T) along increasing v), so normal maps baked by Blender look right.
std::vector<glm::vec4> computeTangents(const MeshData& mesh);

// OBJ models come in any size (the Cornell box spans 559 units, the bunny 0.15): they are centred
// and scaled to fit the unit sphere, so the default camera and lights frame every model alike.
// Primitives already have their documented size and get the identity.
glm::mat4 modelNormalization(const ModelSource& model, const Bounds& bounds);

// The matrix normals go through under `transform` (its upper 3x3's inverse transpose), up to a
// positive factor: callers normalise what it gives. It is taken of the matrix divided by its
// largest entry, so a transform of extreme scale (a model 1e-39 across normalised into the unit
// sphere, a node scaled by 1e30) gives finite normals where the inverse itself overflows.
glm::mat3 normalMatrixUpToScale(const glm::mat4& transform);

// Whether a vertex of `part` has a colour whose alpha is below 1 (MeshData::colours: it is part
// of the opacity), for the renderer's blending and the glTF export's alphaMode.
bool hasTranslucentVertices(const MeshData& mesh, const MeshPart& part);

// Built-in primitives: sphere (radius 1 at the origin), cube (2x2x2), plane (2x2 in XY, normal +Z),
// torus (ring radius 1, tube radius 0.35).
MeshData makePrimitive(Primitive primitive);
// A UV sphere of radius 1 with `slices` around and `stacks` from pole to pole (>= 3 and >= 2).
MeshData makeSphere(int slices, int stacks);

// The mesh of `model`: its primitive, or its file read by loadObj or loadGltf (gltf.h) as its
// extension says.
MeshData loadModelMesh(const ModelSource& model, Diagnostics* diagnostics = nullptr);

// The lights a model file brings, in the scene's world (modelNormalization applied): a glTF
// file's KHR_lights_punctual lights (gltf.h); none for an OBJ or a primitive.
std::vector<Light> modelLights(const ModelSource& model, Diagnostics* diagnostics = nullptr);

// Everything a model file brings, as loadModelMesh, modelMaterials and modelLights give it, with a
// glTF file parsed once rather than three times (opening a model, --render, --export).
struct ModelContents {
    MeshData mesh;
    MaterialMap materials;
    std::vector<Light> lights;
};
ModelContents loadModelContents(const ModelSource& model, Diagnostics* diagnostics = nullptr);

struct ObjModel {
    MeshData mesh;
    std::size_t positionCount = 0;   // "v" statements
    std::size_t normalCount = 0;     // "vn" statements
    std::size_t texcoordCount = 0;   // "vt" statements
    std::size_t faceCount = 0;       // "f" statements (before triangulation)
    bool normalsGenerated = false;   // some or all normals were computed (the file had none for them)
    std::vector<std::string> objects; // names of the shapes ("o"/"g"), in file order
};

// The materials a model file brings, by id (a glTF file's by gltf_materials.h's conversion). An OBJ's: every material of its MTL files (ids are the newmtl
// names; Ka/Kd/Ks/Ns split into O and k), and a default material for each name its faces use
// that no MTL file defines, with a warning. A primitive brings none. Reads the OBJ's structure
// only (much faster than loading it), so a session can be checked before anything is drawn.
MaterialMap modelMaterials(const ModelSource& model, Diagnostics* diagnostics = nullptr);

// Loads an OBJ file (docs/file-formats.md says what is accepted, warned about and refused):
// polygons are triangulated in their own plane (k vertices, k - 2 triangles), negative indices
// resolved, the faces ordered into parts (one per object and material, see MeshPart; the MTL
// files are modelMaterials' to read). Normals the
// file gives are used as given; elsewhere they are generated, angle-weighted over faces at the same
// position, within each smoothing group ("s off" faces stay flat), across edges whose faces meet at
// less than `creaseDeg` (sharper edges stay hard). Errors throw InputError "file:line: problem".
// The file is read once with readInputFile (regular files only, capped at the OBJ size).
ObjModel loadObj(const std::filesystem::path& path, Diagnostics* diagnostics = nullptr,
                 float creaseDeg = kDefaultCreaseDeg);
// The same for text already in memory; `path` names it in messages and locates its MTL files.
ObjModel parseObj(std::string_view text, const std::filesystem::path& path, Diagnostics* diagnostics = nullptr,
                  float creaseDeg = kDefaultCreaseDeg);

} // namespace phong

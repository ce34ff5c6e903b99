#pragma once
// Triangle meshes on the CPU: the built-in primitives and OBJ files, ready for upload.
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"
#include "phong/core/scene.h"

#include <cstdint>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal; // unit length
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return (min + max) * 0.5f; }
    float radius() const; // of the bounding sphere around center()
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // three per triangle, counter-clockwise when seen from outside
    Bounds bounds;
    // Closed (every edge shared by exactly two triangles, positions compared exactly), wound
    // consistently and counter-clockwise seen from outside: its back faces can never be seen.
    bool closedOutward = false;

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Computes MeshData::closedOutward.
bool isClosedOutward(const MeshData& mesh);

Bounds computeBounds(const std::vector<Vertex>& vertices);

// OBJ models come in any size (the Cornell box spans 559 units, the bunny 0.15): they are centred
// and scaled to fit the unit sphere, so the default camera and lights frame every model alike.
// Primitives already have their documented size and get the identity.
glm::mat4 modelNormalization(const ModelSource& model, const Bounds& bounds);

// Built-in primitives: sphere (radius 1 at the origin), cube (2x2x2), plane (2x2 in XY, normal +Z),
// torus (ring radius 1, tube radius 0.35).
MeshData makePrimitive(Primitive primitive);
// A UV sphere of radius 1 with `slices` around and `stacks` from pole to pole (>= 3 and >= 2).
MeshData makeSphere(int slices, int stacks);

struct ObjModel {
    MeshData mesh;
    std::size_t positionCount = 0;   // "v" statements
    std::size_t normalCount = 0;     // "vn" statements
    std::size_t faceCount = 0;       // "f" statements (before triangulation)
    bool normalsGenerated = false;   // some or all normals were computed (the file had none for them)
    std::vector<std::string> objects; // names of the shapes ("o"/"g"), in file order
    std::vector<Material> materials;  // from the MTL file, Ka/Kd/Ks/Ns split into O and k
};

// Loads an OBJ file (docs/file-formats.md says what is accepted, warned about and refused):
// polygons are triangulated in their own plane (k vertices, k - 2 triangles), negative indices
// resolved, several objects merged into one mesh, the MTL files read when present. Normals the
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

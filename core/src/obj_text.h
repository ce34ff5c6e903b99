#pragma once
// One pass over an OBJ file's text: what the file says, before triangulation and normals.
//
// Every statement of the OBJ specification is accepted. Those the editor draws (v, vn, vt, f and
// the grouping statements g, o, s, usemtl, mtllib) are read (vt: u and v; w is checked, not used); the others (free-form
// geometry, points, lines, render attributes: vp, cstype, deg, l, p, t, ctech, ...) are counted
// and reported once each. Whitespace is any of space, tab, form feed, vertical tab and CR; a '#'
// ends the statement wherever it stands; a '\' at the end of a line continues it.
//
// Errors, only where the file cannot mean anything: a number that is not one, a coordinate not
// finite as a 32-bit float, a position index out of range (or 0), an unknown statement (not an
// OBJ file), no faces. They throw InputError "file:line: problem". Normal and texture indices out
// of range are warnings: those corners get generated normals.
#include "phong/core/diagnostics.h"

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

struct ObjText {
    struct Corner {
        std::uint32_t position; // 0-based
        std::int32_t normal;    // 0-based, or -1: none (or dangling), generated
        std::int32_t texcoord = -1; // 0-based, or -1: none (or dangling): (0, 0)
    };
    struct Face {
        std::uint32_t firstCorner;
        std::uint32_t cornerCount;
        std::int32_t smoothingGroup; // 0: "s off" (flat); files without "s" are all group 1
        std::uint32_t line;
        std::uint32_t group; // index into groups
    };
    // A run of faces under one "o"/"g" name and one "usemtl" material.
    struct Group {
        std::string object, material;
    };

    std::vector<glm::vec3> positions;
    // "v x y z r g b" (the MeshLab, ZBrush and Blender extension): one colour per position, sRGB
    // as those programs write it, decoded here; white for a "v" without one. Empty when no "v" has one.
    std::vector<glm::vec3> colours;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texcoords;
    std::vector<Corner> corners;
    std::vector<Face> faces;
    std::vector<Group> groups;
    std::vector<std::string> materialLibraries; // "mtllib" names, in file order
    bool hasSmoothingStatements = false;
};

ObjText readObjText(std::string_view text, const std::string& file, Diagnostics* diagnostics);

// Only the file's structure: the groups (with one Face per "f", its corners not read), the
// "mtllib" names. For the materials a model brings, read before (and much faster than) its mesh.
// Nothing is checked but the statements themselves, and nothing is warned about.
ObjText readObjStructure(std::string_view text, const std::string& file);

} // namespace phong

#pragma once
// A line-by-line check of an OBJ file before tinyobjloader parses it. tinyobjloader accepts
// garbage, reads "nan" as a number and does not range-check indices; this pass refuses all
// three with the line number, so the user learns what is wrong and where.
#include <cstddef>
#include <string>
#include <string_view>

namespace phong {

struct ObjCounts {
    std::size_t positions = 0;
    std::size_t normals = 0;
    std::size_t texcoords = 0;
    std::size_t faces = 0;
    bool hasSmoothingStatements = false;
};

// Checks the text of an OBJ file; throws InputError "file:line: problem".
ObjCounts checkObjText(std::string_view text, const std::string& file);

} // namespace phong

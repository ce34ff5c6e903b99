#include "obj_check.h"

#include "phong/core/diagnostics.h"

#include <array>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace phong {
namespace {

// Statements of the OBJ specification; anything else is not an OBJ file (or is damaged).
constexpr std::array<std::string_view, 36> kKnownStatements{
    "v", "vn", "vt", "vp", "f", "l", "p", "g", "o", "s", "usemtl", "mtllib", "cstype", "deg", "bmat", "step",
    "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "mg", "bevel", "c_interp",
    "d_interp", "lod", "shadow_obj", "trace_obj", "maplib", "usemap", "vc"};

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (j > i) out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

bool parseFinite(std::string_view token, double& out) {
    const std::string text(token);
    char* end = nullptr;
    errno = 0;
    out = std::strtod(text.c_str(), &end);
    // Finite as the 32-bit float the mesh stores: 1e39 is a double but not a float.
    return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(out) &&
           std::abs(out) <= static_cast<double>(std::numeric_limits<float>::max());
}

bool parseIndex(std::string_view token, long& out) {
    if (token.empty()) return false;
    const std::string text(token);
    char* end = nullptr;
    out = std::strtol(text.c_str(), &end, 10);
    return end == text.c_str() + text.size();
}

class Checker {
public:
    explicit Checker(std::string file) : file_(std::move(file)) {}

    void line(std::string_view text, std::size_t number) {
        number_ = number;
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1); // CRLF files
        const std::vector<std::string_view> t = tokens(text);
        if (t.empty() || t[0].front() == '#') return;
        const std::string_view statement = t[0];
        if (statement == "v") {
            numbers(t, 3, "a vertex position");
            ++counts_.positions;
        } else if (statement == "vn") {
            numbers(t, 3, "a normal");
            ++counts_.normals;
        } else if (statement == "vt") {
            numbers(t, 1, "a texture coordinate");
            ++counts_.texcoords;
        } else if (statement == "f") {
            face(t);
            ++counts_.faces;
        } else if (statement == "s") {
            counts_.hasSmoothingStatements = true;
        } else {
            bool known = false;
            for (std::string_view k : kKnownStatements) known = known || k == statement;
            if (!known) {
                std::string shown(statement.substr(0, 20));
                for (char& c : shown)
                    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
                fail("unknown statement \"" + shown + "\" (is this an OBJ file?)");
            }
        }
    }

    ObjCounts finish() {
        for (const auto& [index, line] : positiveIndices_) {
            if (static_cast<std::size_t>(index.value) > countOf(index.kind)) {
                number_ = line;
                fail("index " + std::to_string(index.value) + " is out of range: the file has " +
                     std::to_string(countOf(index.kind)) + " " + kindName(index.kind));
            }
        }
        if (counts_.faces == 0) throw InputError(located(file_, "no faces: nothing to draw"));
        return counts_;
    }

private:
    enum class Kind { Position, Texcoord, Normal };
    struct Index {
        Kind kind;
        long value;
    };

    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(file_ + ":" + std::to_string(number_) + ": " + problem);
    }

    std::size_t countOf(Kind k) const {
        return k == Kind::Position ? counts_.positions : k == Kind::Normal ? counts_.normals : counts_.texcoords;
    }
    static std::string kindName(Kind k) {
        return k == Kind::Position ? "vertex positions" : k == Kind::Normal ? "normals" : "texture coordinates";
    }

    void numbers(const std::vector<std::string_view>& t, std::size_t needed, const std::string& what) {
        if (t.size() < needed + 1) fail(what + " needs " + std::to_string(needed) + " numbers");
        for (std::size_t i = 1; i < t.size(); ++i) {
            double value = 0.0;
            if (!parseFinite(t[i], value))
                fail(quote(t[i], 20) + " in " + what + " is not a finite number");
        }
    }

    void reference(std::string_view token, Kind kind) {
        long value = 0;
        if (!parseIndex(token, value)) fail(quote(token, 20) + " is not an index");
        // tinyobjloader keeps indices in an int; strtol saturates far beyond (and -LONG_MIN overflows).
        if (value > INT_MAX || value < -INT_MAX) fail("index " + quote(token, 20) + " is out of range");
        if (value == 0) fail("index 0 is not allowed (OBJ indices start at 1)");
        if (value < 0 && static_cast<std::size_t>(-value) > countOf(kind))
            fail("relative index " + std::to_string(value) + " reaches before the first of the " +
                 std::to_string(countOf(kind)) + " " + kindName(kind) + " so far");
        if (value > 0) positiveIndices_.push_back({Index{kind, value}, number_});
    }

    void face(const std::vector<std::string_view>& t) {
        if (t.size() < 4) fail("a face needs at least 3 vertices");
        for (std::size_t i = 1; i < t.size(); ++i) {
            const std::string_view corner = t[i];
            const auto slash1 = corner.find('/');
            reference(corner.substr(0, slash1), Kind::Position);
            if (slash1 == std::string_view::npos) continue;
            const std::string_view rest = corner.substr(slash1 + 1);
            const auto slash2 = rest.find('/');
            const std::string_view texcoord = rest.substr(0, slash2);
            if (!texcoord.empty()) reference(texcoord, Kind::Texcoord);
            if (slash2 != std::string_view::npos) reference(rest.substr(slash2 + 1), Kind::Normal);
        }
    }

    std::string file_;
    std::size_t number_ = 0;
    ObjCounts counts_;
    std::vector<std::pair<Index, std::size_t>> positiveIndices_; // checked at the end: forward references
};

} // namespace

ObjCounts checkObjText(std::string_view text, const std::string& file) {
    Checker checker(file);
    std::size_t number = 0;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        checker.line(text.substr(start, end - start), ++number);
        start = end + 1;
    }
    return checker.finish();
}

} // namespace phong

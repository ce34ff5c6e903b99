#include "obj_text.h"

#include "phong/core/reference.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace phong {
namespace {

// The statements of the specification that the editor does not draw, each reported once with
// what it is.
struct NotDrawn {
    std::string_view keyword, what;
};
constexpr std::array<NotDrawn, 31> kNotDrawn{{
    {"vp", "free-form geometry"},  {"cstype", "free-form geometry"}, {"deg", "free-form geometry"},
    {"bmat", "free-form geometry"}, {"step", "free-form geometry"},  {"curv", "free-form geometry"},
    {"curv2", "free-form geometry"}, {"surf", "free-form geometry"}, {"parm", "free-form geometry"},
    {"trim", "free-form geometry"}, {"hole", "free-form geometry"},  {"scrv", "free-form geometry"},
    {"sp", "free-form geometry"},   {"end", "free-form geometry"},   {"con", "free-form geometry"},
    {"p", "points"},                {"l", "lines"},                  {"t", "crease tags"},
    {"mg", "render attributes"},    {"bevel", "render attributes"},  {"c_interp", "render attributes"},
    {"d_interp", "render attributes"}, {"lod", "render attributes"}, {"shadow_obj", "render attributes"},
    {"trace_obj", "render attributes"}, {"ctech", "render attributes"}, {"stech", "render attributes"},
    {"call", "render attributes"},  {"csh", "render attributes"},    {"maplib", "render attributes"},
    {"usemap", "render attributes"},
}};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r'; }

// The statement being read: its tokens, split on OBJ whitespace, up to a '#'.
class Statement {
public:
    void reset(std::string_view text) {
        text_ = text;
        at_ = 0;
    }
    // The next token, or an empty view at the end.
    std::string_view next() {
        while (at_ < text_.size() && isSpace(text_[at_])) ++at_;
        if (at_ < text_.size() && text_[at_] == '#') at_ = text_.size();
        const std::size_t start = at_;
        while (at_ < text_.size() && !isSpace(text_[at_]) && text_[at_] != '#') ++at_;
        return text_.substr(start, at_ - start);
    }

private:
    std::string_view text_;
    std::size_t at_ = 0;
};

class Reader {
public:
    Reader(std::string file, Diagnostics* diagnostics, bool structureOnly)
        : file_(std::move(file)), diagnostics_(diagnostics), structureOnly_(structureOnly) {
        out_.groups.push_back({"", ""});
    }

    void line(std::string_view text, std::uint32_t number) {
        line_ = number;
        statement_.reset(text);
        const std::string_view keyword = statement_.next();
        if (keyword.empty()) return;
        if (structureOnly_ && (keyword == "v" || keyword == "vn" || keyword == "vt")) return;
        if (structureOnly_ && (keyword == "f" || keyword == "fo")) {
            out_.faces.push_back(ObjText::Face{0, 0, smoothing_, line_, currentGroup()});
            return;
        }
        if (keyword == "v") {
            position();
        } else if (keyword == "vn") {
            out_.normals.push_back(vector3("a normal"));
        } else if (keyword == "vt") {
            out_.texcoords.push_back(texcoord());
        } else if (keyword == "f" || keyword == "fo") { // "fo" is the specification's old name for "f"
            face();
        } else if (keyword == "s") {
            smoothing();
        } else if (keyword == "g" || keyword == "o") {
            name(keyword == "o" ? object_ : groupName_);
        } else if (keyword == "usemtl") {
            material_ = rest();
            startGroup();
        } else if (keyword == "mtllib") {
            for (std::string_view t = statement_.next(); !t.empty(); t = statement_.next())
                out_.materialLibraries.emplace_back(t);
        } else {
            notDrawn(keyword);
        }
    }

    ObjText finish() {
        if (structureOnly_) return std::move(out_);
        for (const auto& [corner, line] : forward_) {
            if (out_.corners[corner].position >= out_.positions.size()) {
                line_ = line;
                fail("index " + std::to_string(out_.corners[corner].position + 1) + " is out of range: the file has " +
                     std::to_string(out_.positions.size()) + " vertex positions");
            }
        }
        for (std::size_t i = 0; i < kNotDrawn.size(); ++i)
            if (notDrawnCounts_[i] > 0)
                warn(file_, std::to_string(notDrawnCounts_[i]) + " \"" + std::string(kNotDrawn[i].keyword) + "\" statement" +
                                (notDrawnCounts_[i] > 1 ? "s" : "") + " (" + std::string(kNotDrawn[i].what) + ") not drawn");
        if (danglingNormals_ > 0)
            warn(file_ + ":" + std::to_string(firstDanglingNormal_),
                 std::to_string(danglingNormals_) + " normal index" + (danglingNormals_ > 1 ? "es" : "") +
                     " out of range (the file has " + std::to_string(out_.normals.size()) +
                     " normals): those faces get generated normals");
        if (danglingTexcoords_ > 0)
            warn(file_ + ":" + std::to_string(firstDanglingTexcoord_),
                 std::to_string(danglingTexcoords_) + " texture coordinate index" + (danglingTexcoords_ > 1 ? "es" : "") +
                     " out of range, ignored");
        if (out_.faces.empty()) throw InputError(located(file_, "no faces: nothing to draw"));
        return std::move(out_);
    }

private:
    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(file_ + ":" + std::to_string(line_) + ": " + problem);
    }
    void warn(const std::string& where, const std::string& problem) const {
        if (diagnostics_) diagnostics_->warn(located(where, problem));
    }

    float number(std::string_view token, const std::string& what) {
        const char* begin = token.data();
        const char* end = begin + token.size();
        if (begin != end && *begin == '+') ++begin; // from_chars takes no '+'
        float value = 0.0f;
        const auto [ptr, ec] = std::from_chars(begin, end, value);
        if (ec == std::errc::result_out_of_range && ptr == end) {
            // Too large for a float (1e39 is a double but not a float) is an error; too small is 0.
            const double d = std::strtod(std::string(token).c_str(), nullptr);
            if (std::abs(d) < 1.0) return 0.0f;
        }
        if (ec != std::errc() || ptr != end || !std::isfinite(value))
            fail(quote(token, 20) + " in " + what + " is not a finite number");
        return value;
    }

    std::string_view required(const std::string& what, std::size_t needed, std::size_t i) {
        const std::string_view t = statement_.next();
        if (t.empty()) fail(what + " needs " + std::to_string(needed) + " numbers, found " + std::to_string(i));
        return t;
    }

    // "v x y z [w]" or "v x y z r g b": the three extra numbers of the second are the colour.
    void position() {
        const std::string what = "a vertex position";
        glm::vec3 p;
        for (int i = 0; i < 3; ++i) p[i] = number(required(what, 3, static_cast<std::size_t>(i)), what);
        std::array<float, 4> extra{};
        std::size_t extras = 0;
        for (std::string_view t = statement_.next(); !t.empty(); t = statement_.next()) {
            const float value = number(t, what);
            if (extras < extra.size()) extra[extras] = value;
            ++extras;
        }
        out_.positions.push_back(p);
        if (extras == 3) {
            if (out_.colours.empty()) out_.colours.assign(out_.positions.size() - 1, glm::vec3(1.0f));
            out_.colours.push_back(decodeSrgb(glm::vec3(extra[0], extra[1], extra[2])));
        } else if (!out_.colours.empty()) {
            out_.colours.emplace_back(1.0f);
        }
    }

    glm::vec3 vector3(const std::string& what) {
        glm::vec3 v;
        for (int i = 0; i < 3; ++i) v[i] = number(required(what, 3, static_cast<std::size_t>(i)), what);
        // "vn i j k" has nothing more; extra numbers are checked, not used.
        for (std::string_view t = statement_.next(); !t.empty(); t = statement_.next()) number(t, what);
        return v;
    }

    // "vt u [v [w]]": v defaults to 0, as the specification says; w is checked, not used.
    glm::vec2 texcoord() {
        const std::string what = "a texture coordinate";
        const std::string_view u = statement_.next();
        if (u.empty()) fail(what + " needs 1 number");
        glm::vec2 uv(number(u, what), 0.0f);
        if (const std::string_view v = statement_.next(); !v.empty()) uv.y = number(v, what);
        for (std::string_view t = statement_.next(); !t.empty(); t = statement_.next()) number(t, what);
        return uv;
    }

    // A 1-based or negative (relative) index; 0-based result, or SIZE_MAX when out of range.
    std::int64_t index(std::string_view token, std::size_t count, const char* what) {
        std::int64_t value = 0;
        const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (ec == std::errc::result_out_of_range) fail("index " + quote(token, 20) + " is out of range");
        if (ec != std::errc() || ptr != token.data() + token.size()) fail(quote(token, 20) + " is not an index");
        if (value == 0) fail(std::string("index 0 is not allowed (OBJ indices start at 1) for a ") + what);
        if (value < 0) {
            // Compared without negating: -INT64_MIN does not exist.
            if (value < -static_cast<std::int64_t>(std::min<std::size_t>(count, std::numeric_limits<std::int32_t>::max())))
                return -1;
            return static_cast<std::int64_t>(count) + value;
        }
        if (value > std::numeric_limits<std::int32_t>::max()) fail("index " + quote(token, 20) + " is out of range");
        return value - 1;
    }

    void face() {
        ObjText::Face f{static_cast<std::uint32_t>(out_.corners.size()), 0, smoothing_, line_, currentGroup()};
        for (std::string_view t = statement_.next(); !t.empty(); t = statement_.next()) {
            const std::size_t slash1 = t.find('/');
            const std::int64_t p = index(t.substr(0, slash1), out_.positions.size(), "vertex position");
            if (p < 0)
                fail("relative index " + std::string(t.substr(0, slash1)) + " reaches before the first of the " +
                     std::to_string(out_.positions.size()) + " vertex positions so far");
            ObjText::Corner corner{static_cast<std::uint32_t>(p), -1};
            if (static_cast<std::size_t>(p) >= out_.positions.size()) forward_.push_back({out_.corners.size(), line_});
            if (slash1 != std::string_view::npos) {
                const std::string_view rest = t.substr(slash1 + 1);
                const std::size_t slash2 = rest.find('/');
                const std::string_view texcoord = rest.substr(0, slash2);
                if (!texcoord.empty()) {
                    const std::int64_t vt = index(texcoord, out_.texcoords.size(), "texture coordinate");
                    if (vt < 0 || static_cast<std::size_t>(vt) >= out_.texcoords.size()) {
                        dangling(danglingTexcoords_, firstDanglingTexcoord_);
                    } else {
                        corner.texcoord = static_cast<std::int32_t>(vt);
                    }
                }
                if (slash2 != std::string_view::npos && slash2 + 1 < rest.size()) {
                    const std::int64_t vn = index(rest.substr(slash2 + 1), out_.normals.size(), "normal");
                    if (vn < 0 || static_cast<std::size_t>(vn) >= out_.normals.size()) {
                        dangling(danglingNormals_, firstDanglingNormal_);
                    } else {
                        corner.normal = static_cast<std::int32_t>(vn);
                    }
                }
            }
            out_.corners.push_back(corner);
            ++f.cornerCount;
        }
        if (f.cornerCount < 3) fail("a face needs at least 3 vertices, found " + std::to_string(f.cornerCount));
        // A face with some file normals and some dangling ones is generated whole: consistent shading.
        bool allNormals = true;
        for (std::uint32_t k = 0; k < f.cornerCount; ++k) allNormals = allNormals && out_.corners[f.firstCorner + k].normal >= 0;
        if (!allNormals)
            for (std::uint32_t k = 0; k < f.cornerCount; ++k) out_.corners[f.firstCorner + k].normal = -1;
        out_.faces.push_back(f);
    }

    void dangling(std::size_t& count, std::uint32_t& first) {
        if (count++ == 0) first = line_;
    }

    void smoothing() {
        out_.hasSmoothingStatements = true;
        const std::string_view t = statement_.next();
        if (t == "off" || t == "0") {
            smoothing_ = 0;
            return;
        }
        std::int64_t group = 0;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), group);
        if (ec != std::errc() || ptr != t.data() + t.size() || group < 0) {
            warn(file_ + ":" + std::to_string(line_), "smoothing group " + quote(t, 20) + " is not a number; taken as 1");
            group = 1;
        }
        smoothing_ = static_cast<std::int32_t>(std::min<std::int64_t>(group, std::numeric_limits<std::int32_t>::max()));
    }

    // Everything after the keyword, trimmed: names may hold spaces ("usemtl Cone (Green)").
    std::string rest() {
        std::string joined;
        for (std::string_view t = statement_.next(); !t.empty(); t = statement_.next()) {
            if (!joined.empty()) joined += ' ';
            joined += t;
        }
        return joined;
    }

    void name(std::string& target) {
        target = rest();
        startGroup();
    }

    std::string displayObject() const { return object_.empty() ? groupName_ : groupName_.empty() ? object_ : object_ + "/" + groupName_; }

    void startGroup() { pendingGroup_ = true; }

    std::uint32_t currentGroup() {
        if (pendingGroup_) {
            pendingGroup_ = false;
            const ObjText::Group g{displayObject(), material_};
            const ObjText::Group& last = out_.groups.back();
            if (g.object != last.object || g.material != last.material) {
                // The first group stays only if a face used it.
                if (out_.faces.empty()) out_.groups.back() = g; else out_.groups.push_back(g);
            }
        }
        return static_cast<std::uint32_t>(out_.groups.size() - 1);
    }

    void notDrawn(std::string_view keyword) {
        for (std::size_t i = 0; i < kNotDrawn.size(); ++i)
            if (kNotDrawn[i].keyword == keyword) {
                ++notDrawnCounts_[i];
                return;
            }
        if (keyword == "vc") return; // a common vertex-colour extension: nothing to draw
        fail("unknown statement " + quote(keyword, 20) + " (is this an OBJ file?)");
    }

    std::string file_;
    Diagnostics* diagnostics_;
    bool structureOnly_;
    ObjText out_;
    Statement statement_;
    std::uint32_t line_ = 0;
    std::int32_t smoothing_ = 1;
    std::string object_, groupName_, material_;
    bool pendingGroup_ = false;
    std::array<std::size_t, kNotDrawn.size()> notDrawnCounts_{};
    std::size_t danglingNormals_ = 0, danglingTexcoords_ = 0;
    std::uint32_t firstDanglingNormal_ = 0, firstDanglingTexcoord_ = 0;
    std::vector<std::pair<std::size_t, std::uint32_t>> forward_; // corners naming a later "v", with their line
};

} // namespace

namespace {

ObjText read(std::string_view text, const std::string& file, Diagnostics* diagnostics, bool structureOnly) {
    Reader reader(file, diagnostics, structureOnly);
    std::uint32_t number = 0;
    std::string joined; // a statement continued over lines with '\'
    std::uint32_t joinedFrom = 0;
    for (std::size_t start = 0; start <= text.size();) {
        // A line ends at LF, CR LF or a lone CR (classic Mac OS files).
        std::size_t end = text.find_first_of("\n\r", start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        ++number;
        start = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
        while (!line.empty() && isSpace(line.back())) line.remove_suffix(1);
        // A '\' at the end continues the statement, unless it ends a comment (which would swallow
        // the next line).
        if (!line.empty() && line.back() == '\\' && line.find('#') == std::string_view::npos) {
            if (joined.empty()) joinedFrom = number;
            line.remove_suffix(1);
            joined.append(line);
            joined += ' ';
            if (end == text.size()) break;
            continue;
        }
        if (!joined.empty()) {
            joined.append(line);
            reader.line(joined, joinedFrom);
            joined.clear();
        } else {
            reader.line(line, number);
        }
        if (end == text.size()) break;
    }
    if (!joined.empty()) reader.line(joined, joinedFrom);
    return reader.finish();
}

} // namespace

ObjText readObjText(std::string_view text, const std::string& file, Diagnostics* diagnostics) {
    return read(text, file, diagnostics, false);
}

ObjText readObjStructure(std::string_view text, const std::string& file) { return read(text, file, nullptr, true); }

} // namespace phong

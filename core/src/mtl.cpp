#include "phong/core/mtl.h"

#include "memory_stream.h"
#include "mtl_material.h"
#include "phong/core/atomic_file.h"
#include "phong/core/input_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <glm/vector_relational.hpp>
#include <map>
#include <set>
#include <sstream>

namespace phong {
namespace {

// What one "newmtl" block says that tinyobjloader does not keep: whether it has an "illum" line,
// and that line's number as written (tinyobjloader wraps one beyond int).
struct MtlBlock {
    bool hasIllum = false;
    std::string illum;
};

bool isMtlSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// One pass over the text, before tinyobjloader reads it: the blocks' illum lines, and a check
// that every number of the statements the editor reads is finite as a 32-bit float
// (tinyobjloader reads "inf", "nan" and 1e39 as 0 or infinity without a word).
std::vector<MtlBlock> scanMtl(std::string_view text, const std::string& file) {
    static constexpr std::string_view kNumeric[] = {"Ka", "Kd", "Ks", "Ke", "Tf", "Ns", "Ni", "d", "Tr", "illum"};
    std::vector<MtlBlock> blocks;
    std::string material;
    std::uint32_t number = 0;
    for (std::size_t start = 0; start <= text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++number;
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        std::vector<std::string_view> tokens;
        for (std::size_t i = 0; i < line.size();) {
            while (i < line.size() && isMtlSpace(line[i])) ++i;
            const std::size_t from = i;
            while (i < line.size() && !isMtlSpace(line[i])) ++i;
            if (i > from) tokens.push_back(line.substr(from, i - from));
        }
        if (end == text.size() && tokens.empty()) break;
        if (tokens.empty()) continue;
        if (tokens[0] == "newmtl") {
            blocks.emplace_back();
            material = tokens.size() > 1 ? std::string(tokens[1]) : std::string();
            continue;
        }
        if (std::find(std::begin(kNumeric), std::end(kNumeric), tokens[0]) == std::end(kNumeric)) continue;
        if (tokens[0] == "illum" && !blocks.empty()) {
            blocks.back().hasIllum = true;
            blocks.back().illum = tokens.size() > 1 ? std::string(tokens[1].substr(0, 24)) : std::string();
            continue;
        }
        for (std::size_t t = 1; t < tokens.size(); ++t) {
            const std::string token(tokens[t].substr(0, 64));
            char* parsed = nullptr;
            const double value = std::strtod(token.c_str(), &parsed);
            if (parsed == token.c_str()) continue; // "spectral", "xyz", a file name: not a number
            if (!std::isfinite(value) || std::abs(value) > static_cast<double>(std::numeric_limits<float>::max()))
                throw InputError(located(file + ":" + std::to_string(number),
                                         (material.empty() ? std::string() : "material " + quote(printable(material, 60)) + ": ") +
                                             std::string(tokens[0]) + " value " + quote(printable(tokens[t], 30)) +
                                             " is not a finite number"));
        }
    }
    return blocks;
}

} // namespace

Material materialFromMtl(const tinyobj::material_t& m, bool hasIllum, std::string_view illumText, const std::string& file,
                         Diagnostics* diagnostics) {
    const auto warn = [&](const std::string& problem) {
        if (diagnostics) diagnostics->warn(located(file, "material " + quote(m.name) + ": " + problem));
    };
    const auto reflectance = [&](const tinyobj::real_t* k, const char* key) {
        const glm::vec3 combined{k[0], k[1], k[2]};
        if (glm::any(glm::greaterThan(combined, glm::vec3(1.0f)))) warn(std::string(key) + " above 1 scaled into [0,1]");
        return combined;
    };
    Material material = materialFromReflectances(m.name, reflectance(m.ambient, "Ka"), reflectance(m.diffuse, "Kd"),
                                                  reflectance(m.specular, "Ks"), static_cast<float>(m.shininess));
    // What the illumination models mean in Phong's terms: 0 is colour alone (no ambient, no
    // highlight), 1 has no highlight, 2 is the full equation; 3 and up add reflection, refraction
    // or ray tracing, which a Phong material has not.
    // tinyobjloader reports a missing illum as 0: only a written one counts.
    if (hasIllum && m.illum == 0) {
        material.ka = 0.0f;
        material.ks = 0.0f;
    } else if (hasIllum && m.illum == 1) {
        material.ks = 0.0f;
    } else if (m.illum > 2 || (hasIllum && m.illum < 0)) {
        warn("illum " + (illumText.empty() ? std::to_string(m.illum) : std::string(illumText)) + " (reflection, refraction or ray tracing) has no Phong meaning; drawn as illum 2");
    }
    // tinyobjloader reads Tr as d = 1 - Tr.
    if (m.dissolve < 1.0f) warn("d (or Tr) transparency " + std::to_string(m.dissolve) + " has no Phong meaning; drawn opaque");
    return material;
}

std::string materialsToMtl(std::span<const Material> materials) {
    std::ostringstream out;
    out.precision(9); // enough for every float to read back exactly
    const auto line = [&](const char* key, glm::vec3 v) { out << key << ' ' << v.r << ' ' << v.g << ' ' << v.b << '\n'; };
    out << "# Exported by phong-editor: Ka = ka Oa, Kd = kd Od, Ks = ks Os, Ns = n\n";
    std::set<std::string> used;
    for (const Material& m : materials) {
        // MTL names are one token, and each must be unique in the file.
        std::string name = m.name.empty() ? "material" : m.name;
        std::replace_if(name.begin(), name.end(), [](char c) { return c == ' ' || c == '\t' || c == '#'; }, '_');
        const std::string base = name;
        for (int i = 2; !used.insert(name).second; ++i) name = base + "_" + std::to_string(i);
        out << "\nnewmtl " << name << '\n';
        line("Ka", m.ka * m.Oa);
        line("Kd", m.kd * m.Od);
        line("Ks", m.ks * m.Os);
        out << "Ns " << m.n << "\nillum 2\n";
    }
    return out.str();
}

std::string materialToMtl(const Material& m) { return materialsToMtl(std::span<const Material>(&m, 1)); }

std::string materialsToMtl(const MaterialMap& materials) {
    std::vector<Material> named;
    for (const auto& [id, m] : materials) {
        named.push_back(m);
        named.back().name = id;
    }
    return materialsToMtl(named);
}

void saveMtl(const std::filesystem::path& path, const MaterialMap& materials) {
    writeFileAtomically(path, materialsToMtl(materials));
}

void saveMtl(const std::filesystem::path& path, const Material& material) {
    writeFileAtomically(path, materialToMtl(material));
}

std::vector<Material> loadMtl(const std::filesystem::path& path, Diagnostics* diagnostics) {
    return parseMtl(readInputFile(path, InputKind::Mtl), path.string(), diagnostics);
}

std::vector<Material> parseMtl(std::string_view text, const std::string& file, Diagnostics* diagnostics) {
    // tinyobj returns a default material for a file without any; that is not an MTL file.
    if (text.find("newmtl") == std::string_view::npos) throw InputError(located(file, "no \"newmtl\" material in the file"));
    // A lone CR (classic Mac OS) ends a line too; tinyobjloader knows only LF and CR LF.
    std::string unixText;
    if (text.find('\r') != std::string_view::npos) {
        unixText.reserve(text.size());
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
            unixText += text[i] == '\r' ? '\n' : text[i];
        }
        text = unixText;
    }
    const std::vector<MtlBlock> blocks = scanMtl(text, file);
    std::map<std::string, int> names;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    MemoryStream in(text);
    tinyobj::LoadMtl(&names, &materials, &in, &warning, &error);
    if (!error.empty()) throw InputError(located(file, printable(error, 300)));
    if (materials.empty()) throw InputError(located(file, "no \"newmtl\" material in the file"));
    std::vector<Material> out;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const bool known = i < blocks.size();
        out.push_back(materialFromMtl(materials[i], known && blocks[i].hasIllum, known ? blocks[i].illum : std::string_view(),
                                      file, diagnostics));
    }
    return out;
}

} // namespace phong

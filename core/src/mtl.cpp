#include "phong/core/mtl.h"

#include "memory_stream.h"
#include "mtl_material.h"
#include "phong/core/atomic_file.h"
#include "phong/core/input_file.h"

#include <algorithm>
#include <glm/vector_relational.hpp>
#include <map>
#include <set>
#include <sstream>

namespace phong {
namespace {

// For each "newmtl" in order, whether its block has an "illum" line.
std::vector<bool> illumGiven(std::string_view text) {
    std::vector<bool> given;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
        if (line.starts_with("newmtl")) given.push_back(false);
        else if (line.starts_with("illum") && !given.empty()) given.back() = true;
    }
    return given;
}

} // namespace

Material materialFromMtl(const tinyobj::material_t& m, bool hasIllum, const std::string& file, Diagnostics* diagnostics) {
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
    } else if (m.illum > 2) {
        warn("illum " + std::to_string(m.illum) + " (reflection, refraction or ray tracing) has no Phong meaning; drawn as illum 2");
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
    std::map<std::string, int> names;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    MemoryStream in(text);
    tinyobj::LoadMtl(&names, &materials, &in, &warning, &error);
    if (!error.empty()) throw InputError(located(file, printable(error, 300)));
    if (materials.empty()) throw InputError(located(file, "no \"newmtl\" material in the file"));
    const std::vector<bool> illum = illumGiven(text);
    std::vector<Material> out;
    for (std::size_t i = 0; i < materials.size(); ++i)
        out.push_back(materialFromMtl(materials[i], i < illum.size() && illum[i], file, diagnostics));
    return out;
}

} // namespace phong

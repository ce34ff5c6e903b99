#include "phong/core/mtl.h"

#include "memory_stream.h"
#include "mtl_material.h"
#include "phong/core/atomic_file.h"
#include "phong/core/input_file.h"

#include <algorithm>
#include <glm/vector_relational.hpp>
#include <map>
#include <sstream>

namespace phong {

Material materialFromMtl(const tinyobj::material_t& m, const std::string& file, Diagnostics* diagnostics) {
    const auto reflectance = [&](const tinyobj::real_t* k, const char* key) {
        const glm::vec3 combined{k[0], k[1], k[2]};
        if (diagnostics && glm::any(glm::greaterThan(combined, glm::vec3(1.0f))))
            diagnostics->warn(located(file, "material " + quote(m.name) + ": " + key + " above 1 scaled into [0,1]"));
        return combined;
    };
    return materialFromReflectances(m.name, reflectance(m.ambient, "Ka"), reflectance(m.diffuse, "Kd"),
                                    reflectance(m.specular, "Ks"), static_cast<float>(m.shininess));
}

std::string materialToMtl(const Material& m) {
    std::ostringstream out;
    const auto line = [&](const char* key, glm::vec3 v) { out << key << ' ' << v.r << ' ' << v.g << ' ' << v.b << '\n'; };
    std::string name = m.name;
    std::replace(name.begin(), name.end(), ' ', '_'); // MTL names are one token
    out << "# Exported by phong-editor\nnewmtl " << (name.empty() ? "material" : name) << '\n';
    line("Ka", m.ka * m.Oa);
    line("Kd", m.kd * m.Od);
    line("Ks", m.ks * m.Os);
    out << "Ns " << m.n << "\nillum 2\n";
    return out.str();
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
    std::vector<Material> out;
    for (const tinyobj::material_t& m : materials) out.push_back(materialFromMtl(m, file, diagnostics));
    return out;
}

} // namespace phong

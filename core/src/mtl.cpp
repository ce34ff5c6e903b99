#include "phong/core/mtl.h"

#include "memory_stream.h"
#include "mtl_maps.h"
#include "mtl_material.h"
#include "phong/core/atomic_file.h"
#include "phong/core/gltf_materials.h"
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


// The statements of the PBR extension (as Blender 4 and tinyobjloader know it) with no Phong
// meaning: what each is, and the statement it only qualifies (Blender writes Pcr 0.03 beside
// Pc 0: a coat's roughness matters only where there is a coat).
struct UndrawnPbrValue {
    std::string_view keyword, what, qualifies;
};
constexpr UndrawnPbrValue kUndrawnPbrValues[] = {{"Ps", "sheen", ""},
                                                 {"Pc", "clearcoat", ""},
                                                 {"Pcr", "clearcoat roughness", "Pc"},
                                                 {"aniso", "anisotropy", ""},
                                                 {"anisor", "anisotropy rotation", "aniso"}};

bool isUndrawnPbrValue(std::string_view keyword) {
    return std::any_of(std::begin(kUndrawnPbrValues), std::end(kUndrawnPbrValues),
                       [&](const UndrawnPbrValue& v) { return v.keyword == keyword; });
}

// "Ps (sheen), Pc (clearcoat)": those of a block's statements that are not 0, in the table's order.
std::string undrawnPbrNames(const std::vector<std::string>& notZero) {
    const auto has = [&](std::string_view k) { return std::find(notZero.begin(), notZero.end(), k) != notZero.end(); };
    std::string names;
    for (const UndrawnPbrValue& v : kUndrawnPbrValues)
        if (has(v.keyword) && (v.qualifies.empty() || has(v.qualifies)))
            names += (names.empty() ? "" : ", ") + std::string(v.keyword) + " (" + std::string(v.what) + ")";
    return names;
}

bool isMtlSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// One pass over the text, before tinyobjloader reads it: the blocks' illum lines, and a check
// that every number of the statements the editor reads is finite as a 32-bit float
// (tinyobjloader reads "inf", "nan" and 1e39 as 0 or infinity without a word).
std::vector<MtlBlock> scanMtl(std::string_view text, const std::string& file) {
    static constexpr std::string_view kNumeric[] = {"Ka", "Kd", "Ks", "Ke", "Tf", "Ns", "Ni", "d", "Tr", "illum", "Pr", "Pm"};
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
        if (!blocks.empty()) {
            MtlBlock& block = blocks.back();
            if (tokens[0] == "Kd") block.hasKd = true;
            if (tokens[0] == "Ks") block.hasKs = true;
            if (tokens[0] == "Pr") block.hasPr = true;
            if (tokens[0] == "Pm") block.hasPm = true;
            if (tokens[0] == "Ni") block.hasNi = true;
            if (const auto slot = mapSlotForStatement(tokens[0])) {
                const std::size_t after = static_cast<std::size_t>(tokens[0].data() - line.data()) + tokens[0].size();
                MapStatement statement = parseMapStatement(line.substr(after));
                if (!statement.problem.empty()) {
                    block.badMaps.push_back("line " + std::to_string(number) + ": " + std::string(tokens[0]) + ": " +
                                            statement.problem);
                    continue;
                }
                for (std::string& o : statement.notDrawn)
                    if (std::find(block.undrawnOptions.begin(), block.undrawnOptions.end(), o) == block.undrawnOptions.end())
                        block.undrawnOptions.push_back(std::move(o));
                block.maps[*slot] = std::move(statement.map);
                block.mapLines[static_cast<std::size_t>(*slot)] = number;
                continue;
            }
            if (isUndrawnMapStatement(tokens[0])) {
                block.undrawnMaps.emplace_back(tokens[0]);
                continue;
            }
            // The PBR extension's lobes equation (7) has no term for. Blender 4 writes each of
            // them, 0 where unused: only a value that is not 0 is worth a word.
            if (isUndrawnPbrValue(tokens[0])) {
                const bool notZero = std::any_of(tokens.begin() + 1, tokens.end(), [](std::string_view t) {
                    const std::string token(t.substr(0, 64));
                    return std::strtod(token.c_str(), nullptr) != 0.0;
                });
                if (notZero) block.undrawnValues.emplace_back(tokens[0]);
                continue;
            }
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

namespace {

// The block's maps, each resolved against the MTL's folder (mtl_maps.h says how), with a warning
// for each map found another way than as written.
MaterialMaps resolvedMaps(const MtlBlock& block, const std::string& materialName, const std::string& file,
                          Diagnostics* diagnostics) {
    MaterialMaps maps = block.maps;
    // Absolute, as TextureMap::path promises: a map read through a relative MTL path would
    // otherwise name its image relative to the working folder of the moment.
    std::error_code ec;
    const std::filesystem::path absoluteFile = std::filesystem::absolute(std::filesystem::path(file), ec);
    const std::filesystem::path folder = (ec ? std::filesystem::path(file) : absoluteFile).parent_path();
    for (const MapSlotInfo& info : kMapSlots) {
        std::optional<TextureMap>& map = maps[info.slot];
        if (!map) continue;
        const std::string where = file + ":" + std::to_string(block.mapLines[static_cast<std::size_t>(info.slot)]);
        const std::string written = map->path;
        const ResolvedTexture resolved = resolveTexturePath(folder, written);
        map->path = resolved.path.lexically_normal().string();
        // A file found nowhere is not warned about here: the renderer says so when it draws the
        // map (the same message for a map an edit or a session named), and keeps the model open.
        if (diagnostics && resolved.found && !resolved.how.empty())
            diagnostics->warn(located(where, "material " + quote(materialName) + ": " + std::string(info.key) + " " +
                                                 quote(written, 200) + " found as " + quote(map->path, 200) + " (" +
                                                 resolved.how + ")"));
    }
    return maps;
}

} // namespace

Material materialFromMtl(const tinyobj::material_t& source, const MtlBlock& block, const std::string& file,
                         Diagnostics* diagnostics) {
    const bool hasIllum = block.hasIllum;
    const std::string_view illumText = block.illum;
    tinyobj::material_t m = source;
    // What exporters write when a texture drives a colour: Blender 4.x leaves out Kd (and Ks)
    // beside map_Kd (map_Ks). The map alone is the colour then: K = 1 1 1.
    if (block.maps[MapSlot::Diffuse] && !block.hasKd) std::fill(std::begin(m.diffuse), std::end(m.diffuse), 1.0f);
    if (block.maps[MapSlot::Specular] && !block.hasKs) std::fill(std::begin(m.specular), std::end(m.specular), 1.0f);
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
    if (block.hasPr || block.hasPm) {
        // The PBR extension (Pr roughness, Pm metalness, Kd the base colour, Ni the IOR): the
        // same conversion as a glTF material's (gltf_materials.h), replacing Ka, Ks and Ns.
        PbrMaterial pbr;
        pbr.baseColor = glm::vec4(glm::clamp(reflectance(m.diffuse, "Kd"), 0.0f, 1.0f), 1.0f);
        // With map_Pm the map gives the metalness per texel (texture_map.h): Kd stays the base.
        pbr.metallic = block.hasPm && !block.maps[MapSlot::Metalness] ? std::clamp(static_cast<float>(m.metallic), 0.0f, 1.0f) : 0.0f;
        pbr.roughness = block.hasPr ? std::clamp(static_cast<float>(m.roughness), 0.0f, 1.0f) : 1.0f;
        if (block.hasNi && m.ior >= 1.0f) pbr.ior = static_cast<float>(m.ior);
        material = phongFromPbr(pbr, m.name);
    }
    // Ke: the emission (tinyobjloader reads it; 0 when the file has none).
    material.Ke = glm::clamp(glm::vec3(m.emission[0], m.emission[1], m.emission[2]), 0.0f, kEmissionMax);
    if (!std::isfinite(material.Ke.r + material.Ke.g + material.Ke.b)) material.Ke = glm::vec3(0.0f);
    // What the illumination models mean in Phong's terms: 0 is "a constant color illumination
    // model: the color is the specified Kd" (unlit), 1 has no highlight, 2 is the full equation;
    // 3 and up add reflection, refraction or ray tracing, which a Phong material has not.
    // tinyobjloader reports a missing illum as 0: only a written one counts.
    if (hasIllum && m.illum == 0) {
        material.unlit = true;
    } else if (hasIllum && m.illum == 1) {
        material.ks = 0.0f;
    } else if (m.illum > 2 || (hasIllum && m.illum < 0)) {
        warn("illum " + (illumText.empty() ? std::to_string(m.illum) : std::string(illumText)) + " (reflection, refraction or ray tracing) has no Phong meaning; drawn as illum 2");
    }
    // tinyobjloader reads Tr as d = 1 - Tr. d 0 on a material with nothing else transparent is
    // a known exporter bug (it would make the material invisible): read as d 1.
    if (m.dissolve <= 0.0f && !block.maps[MapSlot::Dissolve]) {
        warn("d 0 (fully transparent) on an otherwise opaque material read as d 1, a known exporter bug");
    } else {
        material.d = std::clamp(static_cast<float>(m.dissolve), 0.0f, 1.0f);
    }
    material.maps = resolvedMaps(block, m.name, file, diagnostics);
    // The ambient term of a textured material sees the texture too: a map_Kd without a map_Ka
    // is the ambient colour's map as well (Blender writes Ka 1 1 1 beside map_Kd, which drew the
    // model under a flat grey veil).
    if (material.maps[MapSlot::Diffuse] && !material.maps[MapSlot::Ambient]) material.maps[MapSlot::Ambient] = material.maps[MapSlot::Diffuse];
    for (const std::string& bad : block.badMaps) warn(bad + "; ignored");
    if (!block.undrawnMaps.empty()) {
        std::string names;
        for (const std::string& n : block.undrawnMaps) names += (names.empty() ? "" : ", ") + n;
        warn(names + " not drawn (no term of equation (7) takes them)");
    }
    if (const std::string names = undrawnPbrNames(block.undrawnValues); !names.empty()) warn(names + " not drawn (no Phong meaning)");
    if (!block.undrawnOptions.empty()) {
        std::string names;
        for (const std::string& n : block.undrawnOptions) names += (names.empty() ? "" : ", ") + n;
        warn("texture options " + names + " parsed but not drawn");
    }
    return material;
}

namespace {

// A map's statement: its options where they differ from the defaults, then the file, relative to
// the MTL's folder where it can be.
std::string mapStatement(const MapSlotInfo& info, const TextureMap& map, const std::filesystem::path& folder) {
    std::ostringstream out;
    out.precision(9);
    out << info.key;
    if (map.offset != glm::vec2(0.0f)) out << " -o " << map.offset.x << ' ' << map.offset.y;
    // MTL has no rotation (a glTF file's texture transform): the map is written without it.
    if (map.scale != glm::vec2(1.0f)) out << " -s " << map.scale.x << ' ' << map.scale.y;
    if (info.slot == MapSlot::Bump && map.bumpMultiplier != 1.0f) out << " -bm " << map.bumpMultiplier;
    if (map.clamp) out << " -clamp on";
    if (map.channel != MapChannel::Default) out << " -imfchan " << kMapChannelNames[static_cast<std::size_t>(map.channel)];
    if (map.base != 0.0f || map.gain != 1.0f) out << " -mm " << map.base << ' ' << map.gain;
    std::filesystem::path file(map.path);
    if (!folder.empty() && file.is_absolute()) {
        const std::filesystem::path relative = file.lexically_relative(std::filesystem::absolute(folder).lexically_normal());
        if (!relative.empty()) file = relative;
    }
    std::string name = oneLine(file.generic_string()); // a path may keep its spaces, not its line breaks
    if (!name.empty() && name[0] == '-') name = "./" + name; // not an option
    out << ' ' << name << '\n';
    return out.str();
}

} // namespace

std::string oneLine(std::string_view text) {
    std::string line(text);
    std::replace_if(line.begin(), line.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }, '_');
    return line;
}

std::string oneToken(std::string_view text) {
    std::string token = oneLine(text);
    std::replace_if(token.begin(), token.end(), [](char c) { return c == ' ' || c == '#'; }, '_');
    return token;
}

std::string uniqueMtlName(const std::string& name, std::set<std::string>& taken) {
    std::string token = oneToken(name.empty() ? "material" : name);
    const std::string base = token;
    for (int i = 2; !taken.insert(token).second; ++i) token = base + "_" + std::to_string(i);
    return token;
}

std::string materialsToMtl(std::span<const Material> materials, const std::filesystem::path& folder) {
    std::ostringstream out;
    out.precision(9); // enough for every float to read back exactly
    const auto line = [&](const char* key, glm::vec3 v) { out << key << ' ' << v.r << ' ' << v.g << ' ' << v.b << '\n'; };
    out << "# Exported by phong-editor: Ka = ka Oa, Kd = kd Od, Ks = ks Os, Ns = n\n";
    std::set<std::string> used;
    for (const Material& m : materials) {
        out << "\nnewmtl " << uniqueMtlName(m.name, used) << '\n';
        line("Ka", m.ka * m.Oa);
        line("Kd", m.kd * m.Od);
        line("Ks", m.ks * m.Os);
        out << "Ns " << m.n << "\nillum " << (m.unlit ? 0 : 2) << '\n';
        if (m.d < 1.0f) out << "d " << m.d << '\n';
        // No MTL statement holds a cutoff: said where a reader of the file sees it.
        if (m.alphaCutoff > 0.0f) out << "# alpha cutoff " << m.alphaCutoff << " left out: MTL has none, d and map_d blend\n";
        if (m.Ke != glm::vec3(0.0f)) line("Ke", m.Ke);
        for (const MapSlotInfo& info : kMapSlots)
            if (const auto& map = m.maps[info.slot]) out << mapStatement(info, *map, folder);
    }
    return out.str();
}

std::string materialToMtl(const Material& m, const std::filesystem::path& folder) {
    return materialsToMtl(std::span<const Material>(&m, 1), folder);
}

std::string materialsToMtl(const MaterialMap& materials, const std::filesystem::path& folder) {
    std::vector<Material> named;
    for (const auto& [id, m] : materials) {
        named.push_back(m);
        named.back().name = id;
    }
    return materialsToMtl(named, folder);
}

void saveMtl(const std::filesystem::path& path, const MaterialMap& materials) {
    writeFileAtomically(path, materialsToMtl(materials, path.parent_path()));
}

void saveMtl(const std::filesystem::path& path, const Material& material) {
    writeFileAtomically(path, materialToMtl(material, path.parent_path()));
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
    const MtlBlock none; // a material tinyobjloader found that the scan did not (it cannot happen; kept safe)
    for (std::size_t i = 0; i < materials.size(); ++i) {
        out.push_back(materialFromMtl(materials[i], i < blocks.size() ? blocks[i] : none, file, diagnostics));
    }
    return out;
}

} // namespace phong

// A glTF file's materials as the scene's: gltf_materials.h's conversion of the factors, and the
// textures that have a map slot to go to, with their samplers and KHR_texture_transform.
#include "gltf_reading.h"
#include "phong/core/gltf.h"
#include "phong/core/gltf_materials.h"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>
#include <map>
#include <set>

namespace phong {
namespace {

float number(const tinygltf::Value& object, const char* key, float fallback) {
    if (!object.IsObject() || !object.Has(key)) return fallback;
    const tinygltf::Value& v = object.Get(key);
    return v.IsNumber() ? static_cast<float>(v.GetNumberAsDouble()) : fallback;
}

// A texCoord as an extension writes it (a JSON number, where tinygltf's textureInfo keeps an
// int): the set's index, or -1 for one that names no set (negative, fractional, past any count),
// so a cast never sees a value past int's range.
int texCoordSet(const tinygltf::Value& object, int fallback) {
    if (!object.IsObject() || !object.Has("texCoord")) return fallback;
    const tinygltf::Value& v = object.Get("texCoord");
    const double written = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
    return written >= 0.0 && written <= 1e6 && written == std::floor(written) ? static_cast<int>(written) : -1;
}

glm::vec3 colour(const tinygltf::Value& object, const char* key, glm::vec3 fallback) { return colourOf(object, key).value_or(fallback); }

// What the conversion leaves out: per feature, the materials that have it, said once for the file.
class LeftOut {
public:
    void startMaterial(std::size_t index) { material_ = index; }
    void add(const std::string& feature) { materials_[feature].insert(material_); }
    void report(const std::string& file, Diagnostics* diagnostics) const {
        if (!diagnostics || materials_.empty()) return;
        std::string list;
        for (const auto& [feature, which] : materials_)
            list += (list.empty() ? "" : ", ") + feature + " (" + std::to_string(which.size()) +
                    (which.size() == 1 ? " material)" : " materials)");
        diagnostics->warn(located(file, "no Phong meaning, left out: " + list));
    }

private:
    std::size_t material_ = 0;
    std::map<std::string, std::set<std::size_t>> materials_;
};

class MapReader {
public:
    MapReader(const tinygltf::Model& model, const std::filesystem::path& path, LeftOut& leftOut)
        : model_(model), leftOut_(leftOut) {
        const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
        container_ = absolute.string();
        folder_ = absolute.parent_path();
    }

    // The map a textureInfo (index, texCoord, extensions) names; nullopt when it names no image.
    std::optional<TextureMap> map(int textureIndex, int texCoord, const tinygltf::ExtensionMap& extensions, const std::string& slot) {
        if (textureIndex < 0 || static_cast<std::size_t>(textureIndex) >= model_.textures.size()) return std::nullopt;
        const tinygltf::Texture& texture = model_.textures[static_cast<std::size_t>(textureIndex)];
        if (texture.source < 0 || static_cast<std::size_t>(texture.source) >= model_.images.size()) return std::nullopt;
        const tinygltf::Image& image = model_.images[static_cast<std::size_t>(texture.source)];
        TextureMap map;
        map.path = image.uri.empty() ? container_ + std::string(kGltfImageFragment) + std::to_string(texture.source)
                                     : (folder_ / decodeUri(image.uri)).lexically_normal().string();
        if (texture.sampler >= 0 && static_cast<std::size_t>(texture.sampler) < model_.samplers.size()) {
            const tinygltf::Sampler& sampler = model_.samplers[static_cast<std::size_t>(texture.sampler)];
            map.clamp = sampler.wrapS == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE || sampler.wrapT == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
            if (sampler.wrapS == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT || sampler.wrapT == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT)
                leftOut_.add("MIRRORED_REPEAT wrapping");
            if (sampler.wrapS != sampler.wrapT) leftOut_.add("different wrapping in s and t");
        }
        glm::vec2 offset(0.0f), scale(1.0f);
        float rotation = 0.0f;
        if (const auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
            const tinygltf::Value& t = it->second;
            if (t.Has("offset") && t.Get("offset").ArrayLen() == 2)
                offset = {static_cast<float>(t.Get("offset").Get(0).GetNumberAsDouble()),
                          static_cast<float>(t.Get("offset").Get(1).GetNumberAsDouble())};
            if (t.Has("scale") && t.Get("scale").ArrayLen() == 2)
                scale = {static_cast<float>(t.Get("scale").Get(0).GetNumberAsDouble()),
                         static_cast<float>(t.Get("scale").Get(1).GetNumberAsDouble())};
            rotation = number(t, "rotation", 0.0f);
            texCoord = texCoordSet(t, texCoord);
        }
        // Two sets are drawn (TextureMap::texCoord); a map on a third or later reads the first.
        if (texCoord == 1) map.texCoord = 1;
        else if (texCoord < 0) leftOut_.add(slot + " on a texCoord that names no set");
        else if (texCoord != 0) leftOut_.add(slot + " on TEXCOORD_" + std::to_string(texCoord));
        // glTF's transform maps (u, v), v down the image, to offset + R scale (u, v) with
        // R = (cos r, sin r; -sin r, cos r): the image turns counter-clockwise as the viewers and
        // the TextureTransformTest sample have it (its green marker). In this program's
        // coordinates (v up: v' = 1 - v) that is the same scale, a counter-clockwise rotation by r
        // (mapCoordinates), and the offset (o.x + sin(r) s.y, 1 - o.y - cos(r) s.y): where
        // glTF's (0, 0), this program's (0, 1), goes.
        map.scale = scale;
        map.rotationDeg = glm::degrees(rotation);
        map.offset = {offset.x + std::sin(rotation) * scale.y, 1.0f - offset.y - std::cos(rotation) * scale.y};
        return map;
    }

private:
    const tinygltf::Model& model_;
    LeftOut& leftOut_;
    std::string container_;
    std::filesystem::path folder_;
};

int textureIndexIn(const tinygltf::Value& object, const char* key, int* texCoord, tinygltf::ExtensionMap* extensions) {
    if (!object.IsObject() || !object.Has(key)) return -1;
    const tinygltf::Value& info = object.Get(key);
    *texCoord = texCoordSet(info, 0);
    if (info.Has("extensions") && info.Get("extensions").IsObject()) {
        const tinygltf::Value& ext = info.Get("extensions");
        for (const std::string& name : ext.Keys()) (*extensions)[name] = ext.Get(name);
    }
    return static_cast<int>(number(info, "index", -1.0f));
}

// This program's export keeps each material's own values in extras.phong (docs/file-formats.md,
// "glTF export"); where they are there, whole and in range, they replace the conversion's.
void applyPhongExtras(const tinygltf::Value& extras, Material& m) {
    if (!extras.IsObject() || !extras.Has("phong")) return;
    const tinygltf::Value& p = extras.Get("phong");
    for (const char* key : {"Oa", "Od", "Os"})
        if (!p.Has(key) || !p.Get(key).IsArray() || p.Get(key).ArrayLen() != 3) return;
    for (const char* key : {"ka", "kd", "ks", "n", "d"})
        if (!p.Has(key) || !p.Get(key).IsNumber()) return;
    const auto unitColour = [&](const char* key) { return glm::clamp(colour(p, key, glm::vec3(1.0f)), 0.0f, 1.0f); };
    const auto unit = [&](const char* key) { return std::clamp(number(p, key, 0.0f), 0.0f, 1.0f); };
    m.Oa = unitColour("Oa");
    m.Od = unitColour("Od");
    m.Os = unitColour("Os");
    m.ka = unit("ka");
    m.kd = unit("kd");
    m.ks = unit("ks");
    m.d = unit("d");
    m.n = std::clamp(number(p, "n", 32.0f), kShininessMin, kShininessMax);
}

// Emission: emissiveFactor times KHR_materials_emissive_strength's emissiveStrength is Ke (at most
// kEmissionMax), emissiveTexture map_Ke (sRGB), added after the lights as the specification's emissive is.
void applyEmission(const tinygltf::Material& source, MapReader& maps, Material& m) {
    float strength = 1.0f;
    if (const auto it = source.extensions.find("KHR_materials_emissive_strength"); it != source.extensions.end())
        strength = std::max(0.0f, number(it->second, "emissiveStrength", 1.0f));
    if (source.emissiveFactor.size() == 3)
        m.Ke = glm::vec3(static_cast<float>(source.emissiveFactor[0]), static_cast<float>(source.emissiveFactor[1]),
                         static_cast<float>(source.emissiveFactor[2])) * strength;
    if (!std::isfinite(m.Ke.r + m.Ke.g + m.Ke.b)) m.Ke = glm::vec3(0.0f);
    m.Ke = glm::clamp(m.Ke, 0.0f, kEmissionMax);
    m.maps[MapSlot::Emission] = maps.map(source.emissiveTexture.index, source.emissiveTexture.texCoord,
                                         source.emissiveTexture.extensions, "emissiveTexture");
}

// alphaMode BLEND or MASK: the base colour's alpha is the opacity, per texel where a texture
// gives it (the specification's baseColorFactor A x texture A): map_d reading the base colour
// texture's alpha (-imfchan m), beside d, the factor's alpha. An image without alpha reads 1.
void applyBaseAlpha(bool blended, const std::optional<TextureMap>& baseColour, Material& m) {
    if (!blended || !baseColour) return;
    TextureMap opacity = *baseColour;
    opacity.channel = MapChannel::Matte;
    m.maps[MapSlot::Dissolve] = opacity;
}

// occlusionTexture: its R, as 1 + strength (R - 1) (the specification's), multiplies the indirect
// light: the ambient term and the environment's diffuse light. "occlusion -imfchan r -mm
// (1 - strength) strength".
void applyOcclusion(const tinygltf::Material& source, MapReader& maps, Material& m) {
    const tinygltf::OcclusionTextureInfo& info = source.occlusionTexture;
    std::optional<TextureMap> map = maps.map(info.index, info.texCoord, info.extensions, "occlusionTexture");
    if (!map) return;
    const float strength = std::clamp(static_cast<float>(info.strength), 0.0f, 1.0f);
    map->channel = MapChannel::Red;
    map->base = 1.0f - strength;
    map->gain = strength;
    m.maps[MapSlot::Occlusion] = map;
}

// KHR_materials_specular: its factors into `in`; its specularColorTexture (or, alone, its
// specularTexture) is the map_Ks it returns.
std::optional<TextureMap> readSpecular(const tinygltf::Value& value, PbrMaterial& in, MapReader& maps, LeftOut& leftOut) {
    in.specular = number(value, "specularFactor", 1.0f);
    in.specularColor = colour(value, "specularColorFactor", glm::vec3(1.0f));
    std::optional<TextureMap> specularMap;
    int texCoord = 0;
    tinygltf::ExtensionMap ext;
    if (const int t = textureIndexIn(value, "specularColorTexture", &texCoord, &ext); t >= 0)
        specularMap = maps.map(t, texCoord, ext, "specularColorTexture");
    // specularTexture's alpha scales the specular per texel: alone, it is map_Ks reading
    // its alpha (-imfchan m) as a grey. Beside a specularColorTexture a map_Ks cannot hold
    // both (unless they are one image's rgb and alpha, which one map cannot say either).
    ext.clear();
    if (const int t = textureIndexIn(value, "specularTexture", &texCoord, &ext); t >= 0) {
        if (specularMap) {
            leftOut.add("specularTexture beside a specularColorTexture");
        } else if ((specularMap = maps.map(t, texCoord, ext, "specularTexture"))) {
            specularMap->channel = MapChannel::Matte;
        }
    }
    return specularMap;
}

// KHR_materials_pbrSpecularGlossiness, the older specular workflow: a diffuse colour and a
// specular colour, glossiness the opposite of roughness; it replaces the metallic-roughness values.
Material convertSpecularGlossiness(const tinygltf::Material& source, const tinygltf::Value& value, std::string name,
                                   bool blended, MapReader& maps) {
    const glm::vec3 diffuse = colour(value, "diffuseFactor", glm::vec3(1.0f));
    const float alpha = value.Has("diffuseFactor") && value.Get("diffuseFactor").ArrayLen() == 4
                            ? static_cast<float>(value.Get("diffuseFactor").Get(3).GetNumberAsDouble())
                            : 1.0f;
    Material m = materialFromReflectances(std::move(name), diffuse, diffuse, colour(value, "specularFactor", glm::vec3(1.0f)),
                                          shininessFromRoughness(1.0f - number(value, "glossinessFactor", 1.0f)));
    m.d = blended ? alpha : 1.0f;
    applyEmission(source, maps, m);
    applyOcclusion(source, maps, m);
    int texCoord = 0;
    tinygltf::ExtensionMap ext;
    if (const int t = textureIndexIn(value, "diffuseTexture", &texCoord, &ext); t >= 0)
        m.maps[MapSlot::Diffuse] = m.maps[MapSlot::Ambient] = maps.map(t, texCoord, ext, "diffuseTexture");
    applyBaseAlpha(blended, m.maps[MapSlot::Diffuse], m);
    ext.clear();
    if (const int t = textureIndexIn(value, "specularGlossinessTexture", &texCoord, &ext); t >= 0) {
        // Its RGB the specular colour (sRGB), its alpha the glossiness: per texel the
        // roughness 1 - glossinessFactor A (map_Pr -imfchan m -mm 1 -glossinessFactor).
        m.maps[MapSlot::Specular] = maps.map(t, texCoord, ext, "specularGlossinessTexture");
        if (m.maps[MapSlot::Specular]) {
            TextureMap roughness = *m.maps[MapSlot::Specular];
            roughness.channel = MapChannel::Matte;
            roughness.base = 1.0f;
            roughness.gain = -std::clamp(number(value, "glossinessFactor", 1.0f), 0.0f, 1.0f);
            m.maps[MapSlot::Roughness] = roughness;
        }
    }
    return m;
}

// A metallic-roughness texture: the conversion is made per texel (texture_map.h's map_Pm and
// map_Pr, the texture's B and G times the factors), so the material keeps the base colour as
// kd Od and the dielectric's reflectance as ks Os; n is the roughness factor's, shown where
// the map is not drawn.
Material convertMetallicRoughness(const tinygltf::Material& source, PbrMaterial in, std::string name, MapReader& maps) {
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    std::optional<TextureMap> metalRoughness = maps.map(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                                        pbr.metallicRoughnessTexture.extensions, "metallicRoughnessTexture");
    const float metallicFactor = in.metallic;
    if (metalRoughness) in.metallic = 0.0f;
    Material m = phongFromPbr(in, std::move(name));
    if (metalRoughness) {
        TextureMap metalness = *metalRoughness, roughness = *metalRoughness;
        metalness.channel = MapChannel::Blue;
        metalness.gain = std::clamp(metallicFactor, 0.0f, 1.0f);
        roughness.channel = MapChannel::Green;
        roughness.gain = std::clamp(in.roughness, 0.0f, 1.0f);
        m.maps[MapSlot::Metalness] = metalness;
        m.maps[MapSlot::Roughness] = roughness;
    }
    return m;
}

Material convertWorkflow(const tinygltf::Material& source, std::string name, MapReader& maps, LeftOut& leftOut) {
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    PbrMaterial in;
    if (pbr.baseColorFactor.size() == 4)
        in.baseColor = {static_cast<float>(pbr.baseColorFactor[0]), static_cast<float>(pbr.baseColorFactor[1]),
                        static_cast<float>(pbr.baseColorFactor[2]), static_cast<float>(pbr.baseColorFactor[3])};
    in.metallic = static_cast<float>(pbr.metallicFactor);
    in.roughness = static_cast<float>(pbr.roughnessFactor);
    in.blended = source.alphaMode == "BLEND" || source.alphaMode == "MASK";

    std::optional<TextureMap> diffuseMap = maps.map(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                                    pbr.baseColorTexture.extensions, "baseColorTexture");
    if (source.extensions.count("KHR_materials_unlit")) {
        // KHR_materials_unlit: the base colour (factor, texture, COLOR_0) alone, lit by nothing;
        // the specification has every other property ignored.
        in.metallic = 0.0f;
        Material m = phongFromPbr(in, std::move(name));
        applyPhongExtras(source.extras, m);
        m.unlit = true;
        m.maps[MapSlot::Diffuse] = m.maps[MapSlot::Ambient] = diffuseMap;
        applyBaseAlpha(in.blended, diffuseMap, m);
        return m;
    }
    std::optional<TextureMap> specularMap;
    for (const auto& [extension, value] : source.extensions) {
        if (extension == "KHR_materials_specular") {
            specularMap = readSpecular(value, in, maps, leftOut);
        } else if (extension == "KHR_materials_emissive_strength") {
            // read by applyEmission
        } else if (extension == "KHR_materials_ior") {
            in.ior = number(value, "ior", 1.5f);
        } else if (extension == "KHR_materials_pbrSpecularGlossiness") {
            return convertSpecularGlossiness(source, value, std::move(name), in.blended, maps);
        } else {
            leftOut.add(extension);
        }
    }
    Material m = convertMetallicRoughness(source, in, std::move(name), maps);
    applyPhongExtras(source.extras, m);
    // glTF has no ambient term: the ambient light sees the base colour, per texel (ka Oa = kd Od).
    m.maps[MapSlot::Diffuse] = m.maps[MapSlot::Ambient] = diffuseMap;
    applyBaseAlpha(in.blended, diffuseMap, m);
    m.maps[MapSlot::Specular] = specularMap;
    if (source.normalTexture.index >= 0) {
        m.maps[MapSlot::Normal] = maps.map(source.normalTexture.index, source.normalTexture.texCoord,
                                           source.normalTexture.extensions, "normalTexture");
        if (source.normalTexture.scale != 1.0) leftOut.add("normalTexture scale");
    }
    applyEmission(source, maps, m);
    applyOcclusion(source, maps, m);
    return m;
}

// alphaMode MASK: opaque where the alpha (d map_d, as BLEND reads it) is at least alphaCutoff,
// not drawn elsewhere. A cutoff of 0 keeps every pixel: an opaque material.
void applyAlphaMask(const tinygltf::Material& source, Material& m) {
    if (source.alphaMode != "MASK") return;
    const double cutoff = std::isfinite(source.alphaCutoff) ? std::clamp(source.alphaCutoff, 0.0, 1.0) : 0.5;
    if (cutoff > 0.0) {
        m.alphaCutoff = static_cast<float>(cutoff);
    } else {
        m.d = 1.0f;
        m.maps[MapSlot::Dissolve].reset();
    }
}

Material convert(const tinygltf::Material& source, std::string name, MapReader& maps, LeftOut& leftOut) {
    Material m = convertWorkflow(source, std::move(name), maps, leftOut);
    applyAlphaMask(source, m);
    return m;
}

} // namespace

GltfMaterials gltfMaterials(const tinygltf::Model& model, const std::filesystem::path& path, Diagnostics* diagnostics) {
    GltfMaterials out;
    LeftOut leftOut;
    MapReader maps(model, path, leftOut);
    std::size_t tooMany = 0;
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& source = model.materials[i];
        // "default" stays the scene's own, so a part without a material keeps one to edit. The cap
        // first: past it no id is made (100,000 same-named materials would each try 256 numbers).
        if (out.byId.size() + 1 >= static_cast<std::size_t>(kMaxMaterials)) {
            ++tooMany;
            out.idOfIndex.emplace_back(); // its parts get the default material
            continue;
        }
        const std::string name = source.name.empty() ? "material" + std::to_string(i) : source.name;
        std::string id = materialIdFromName(name);
        for (int k = 2; out.byId.count(id); ++k) id = materialIdFromName(name + " (" + std::to_string(k) + ")");
        out.idOfIndex.push_back(id);
        leftOut.startMaterial(i);
        out.byId.emplace(id, convert(source, name, maps, leftOut));
    }
    leftOut.report(path.string(), diagnostics);
    if (tooMany > 0 && diagnostics)
        diagnostics->warn(located(path.string(), std::to_string(tooMany) + " materials left out: a scene holds at most " +
                                                     std::to_string(kMaxMaterials) + "; their parts get the default"));
    return out;
}

} // namespace phong

#include "scene_textures.h"

#include <cmath>
#include <glm/trigonometric.hpp>

#include "phong/core/normal_maps.h"

#include <algorithm>
#include <limits>
#include <string_view>
#include <utility>

namespace phong {
namespace {

constexpr const char* kSamplerNames[kSampledMapSlots] = {"uMapKa", "uMapKd", "uMapKs", "uMapNs", "uMapD", "uMapBump", "uMapNorm", "uMapPm", "uMapPr", "uMapKe", "uMapOcclusion"};

// -imfchan as the weights of r, g, b and a that texture_maps.glsl dots a texel with; the core's
// sampleMap reads the same channels (Rec. 709 luminance; a grey image's one channel).
std::array<float, 4> channelWeights(MapChannel channel, int fileChannels) {
    switch (channel) {
    case MapChannel::Red:
    case MapChannel::Depth: return {1, 0, 0, 0};
    case MapChannel::Green: return {0, 1, 0, 0};
    case MapChannel::Blue: return {0, 0, 1, 0};
    case MapChannel::Matte: return {0, 0, 0, 1};
    case MapChannel::Luminance: break;
    case MapChannel::Default:
        if (fileChannels <= 2) return {1, 0, 0, 0};
        break;
    }
    return {0.2126f, 0.7152f, 0.0722f, 0.0f};
}

// Which channels of a scalar map hold only 0 and 1 (bit per MapChannel): a map_d that does is a
// cut-out, drawn opaque with holes; one that does not is blended. Read once, at upload.
int binaryChannels(const TextureImage& image) {
    bool r = true, g = true, b = true, a = true, grey = true;
    const auto binary = [](std::uint8_t v) { return v == 0 || v == 255; };
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        const std::uint8_t* t = &image.rgba[i];
        r = r && binary(t[0]), g = g && binary(t[1]), b = b && binary(t[2]), a = a && binary(t[3]);
        grey = grey && ((t[0] == 0 && t[1] == 0 && t[2] == 0) || (t[0] == 255 && t[1] == 255 && t[2] == 255));
    }
    const auto bit = [](MapChannel c) { return 1 << static_cast<int>(c); };
    int bits = 0;
    if (r) bits |= bit(MapChannel::Red) | bit(MapChannel::Depth);
    if (g) bits |= bit(MapChannel::Green);
    if (b) bits |= bit(MapChannel::Blue);
    if (a) bits |= bit(MapChannel::Matte);
    if (grey) bits |= bit(MapChannel::Luminance);
    if (image.channels <= 2 ? r : grey) bits |= bit(MapChannel::Default);
    return bits;
}

gl::Sampler makeSampler(GLint wrap, float anisotropy) {
    gl::Sampler s = gl::Sampler::create();
    glSamplerParameteri(s.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glSamplerParameteri(s.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(s.id(), GL_TEXTURE_WRAP_S, wrap);
    glSamplerParameteri(s.id(), GL_TEXTURE_WRAP_T, wrap);
    if (anisotropy > 1.0f) glSamplerParameterf(s.id(), GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
    return s;
}

} // namespace

MapUniforms MapUniforms::of(GLuint program) {
    MapUniforms u;
    u.mask = glGetUniformLocation(program, "uMapMask");
    u.texCoord1 = glGetUniformLocation(program, "uMapTexCoord1");
    u.transform = glGetUniformLocation(program, "uMapTransform");
    u.rotation = glGetUniformLocation(program, "uMapRotation");
    u.channel = glGetUniformLocation(program, "uMapChannel");
    u.range = glGetUniformLocation(program, "uMapRange");
    u.cutBelow = glGetUniformLocation(program, "uCutBelow");
    glUseProgram(program);
    for (std::size_t i = 0; i < kSampledMapSlots; ++i)
        glUniform1i(glGetUniformLocation(program, kSamplerNames[i]), kFirstMapUnit + static_cast<GLint>(i));
    glUseProgram(0);
    return u;
}

SceneTextures::SceneTextures() {
    // Anisotropic filtering (8x) where the GL has it, but not on Mesa's llvmpipe: its anisotropic
    // sampler blurs magnified texels into diamonds (tests/render/texture_test.cpp differed from
    // the reference by up to 100/255 with it on), and there it is also the slow path.
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const bool llvmpipe = renderer && std::string_view(renderer).find("llvmpipe") != std::string_view::npos;
    if (!llvmpipe &&
        (epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") || epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic"))) {
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &maxAnisotropy_);
        maxAnisotropy_ = std::min(maxAnisotropy_, 8.0f);
    }
    wrap_ = makeSampler(GL_REPEAT, maxAnisotropy_);
    clamp_ = makeSampler(GL_CLAMP_TO_EDGE, maxAnisotropy_);
}

void SceneTextures::report(const std::string& key, const std::string& message) {
    if (reported_.insert(key).second) problems_.push_back(message);
}



void SceneTextures::reload() {
    library_.reload();
    for (auto& t : textures_) t.clear();
    for (auto& u : unavailable_) u.clear();
    reported_.clear();
    notedNormalMaps_.clear();
    reportedNoTexcoords_ = false;
    bytesUsed_ = 0;
}

GLuint SceneTextures::textureFor(const std::string& material, const MapSlotInfo& slot, const TextureMap& map) {
    auto& textures = textures_[slot.colour ? 1 : 0];
    auto& unavailable = unavailable_[slot.colour ? 1 : 0];
    if (const auto it = textures.find(map.path); it != textures.end()) return it->second.texture.id();
    if (unavailable.find(map.path) != unavailable.end()) return 0; // reported when first found so
    const std::string what = "material " + quote(material) + ": " + std::string(slot.key) + " " + quote(map.path, 200) + ": ";
    const auto image = library_.get(map.path);
    if (!image) {
        unavailable.insert(map.path);
        std::string problem = library_.problem(map.path);
        // The library's message starts with the path: say it once.
        if (problem.rfind(map.path + ": ", 0) == 0) problem = problem.substr(map.path.size() + 2);
        report(material + "\n" + std::string(slot.key), what + problem + "; drawn without it");
        return 0;
    }
    const std::uint64_t bytes = static_cast<std::uint64_t>(image->bytes()) * 4 / 3; // with the mip chain
    if (bytesUsed_ + bytes > kMaxTextureMemoryBytes) {
        unavailable.insert(map.path);
        report(material + "\n" + std::string(slot.key),
               what + "the texture maps would take more than " + std::to_string(kMaxTextureMemoryBytes >> 20) +
                   " MiB of GPU memory; drawn without it");
        return 0;
    }
    GpuTexture t{gl::Texture::create(), bytes, image->width, image->height, slot.colour ? 0 : binaryChannels(*image)};
    glBindTexture(GL_TEXTURE_2D, t.texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, slot.colour ? GL_SRGB8_ALPHA8 : GL_RGBA8, image->width, image->height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image->rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
    bytesUsed_ += bytes;
    const GLuint id = t.texture.id();
    textures.emplace(map.path, std::move(t));
    return id;
}

bool SceneTextures::update(const Scene& scene, const DrawnModel& model, bool withMaps) {
    bool anyMaterial = false;
    anyBlended_ = anyHidden_ = false;
    // The materials drawing a part whose vertex colours' alpha is below 1 somewhere.
    translucentVertices_.fill(false);
    for (std::size_t part = 0; part < model.parts().size(); ++part)
        if (model.partHasTranslucentVertices(part))
            translucentVertices_[static_cast<std::size_t>(std::clamp(model.partMaterials()[part], 0, kMaxMaterials - 1))] = true;
    std::size_t index = 0;
    for (const auto& [id, m] : scene.materials) {
        if (index == bindings_.size()) break;
        MaterialBinding& b = bindings_[index++];
        b.mask = 0;
        b.texCoord1 = 0;
        // An alpha cutoff makes the part opaque whatever d and map_d say; without a drawn map_d
        // the cut is the same over the whole part (hidden under it, whole above it).
        const bool cutByAlpha = m.alphaCutoff > 0.0f;
        b.blended = !cutByAlpha && (m.d < 1.0f || translucentVertices_[index - 1]);
        b.hidden = cutByAlpha && m.d < m.alphaCutoff;
        // d map_d alpha < c where map_d alpha < c / d (d 0: everywhere).
        b.cutBelow = cutByAlpha ? (m.d > 0.0f ? m.alphaCutoff / m.d : std::numeric_limits<float>::max()) : 0.5f;
        anyBlended_ = anyBlended_ || b.blended;
        if (m.maps.empty() || !withMaps) {
            anyHidden_ = anyHidden_ || b.hidden;
            continue;
        }
        if (!model.hasTexCoords()) {
            if (!reportedNoTexcoords_) // once, and no allocation per frame
                report("\ntexcoords", "the model has no texture coordinates (no vt in the OBJ): its materials' texture maps are not drawn");
            reportedNoTexcoords_ = true;
            continue;
        }
        const NormalChangingMaps normalMaps = normalChangingMaps(m, library_);
        if (normalMaps.bumpIsNormalMap && notedNormalMaps_.find(id) == notedNormalMaps_.end()) { // once: no allocation per frame
            notedNormalMaps_.insert(id);
            notes_.push_back("material " + quote(id) + ": map_Bump " + quote(m.maps[MapSlot::Bump]->path, 200) +
                             " holds a normal map (its texels are unit vectors around +Z): " +
                             (normalMaps.normal == &*m.maps[MapSlot::Bump] ? "drawn as norm" : "not drawn, the material's norm is"));
        }
        for (std::size_t slot = 0; slot < kSampledMapSlots; ++slot) {
            const MapSlotInfo& info = kMapSlots[slot];
            // Bump and normal slots take what normal_maps.h's rule gives them.
            const TextureMap* map = info.slot == MapSlot::Bump     ? normalMaps.bump
                                    : info.slot == MapSlot::Normal ? normalMaps.normal
                                    : m.maps[info.slot]            ? &*m.maps[info.slot]
                                                                   : nullptr;
            b.rotation[slot * 2] = 1.0f; // no rotation, unless the map has one
            b.rotation[slot * 2 + 1] = 0.0f;
            if (!map) continue;
            const GLuint texture = textureFor(id, info, *map);
            if (!texture) continue;
            b.texture[slot] = texture;
            b.clamp[slot] = map->clamp;
            b.mask |= 1 << slot;
            if (map->texCoord == 1) b.texCoord1 |= 1 << slot;
            const float transform[4] = {map->scale.x, map->scale.y, map->offset.x, map->offset.y};
            std::copy(std::begin(transform), std::end(transform), b.transform.begin() + static_cast<std::ptrdiff_t>(slot * 4));
            b.rotation[slot * 2] = std::cos(glm::radians(map->rotationDeg));
            b.rotation[slot * 2 + 1] = std::sin(glm::radians(map->rotationDeg));
            const auto image = library_.get(map->path);
            // A colour map reads its rgb; given an -imfchan, that one channel as a grey (zeros: the rgb).
            const std::array<float, 4> weights = info.colour && map->channel == MapChannel::Default
                                                     ? std::array<float, 4>{0, 0, 0, 0}
                                                     : channelWeights(map->channel, image ? image->channels : 4);
            std::copy(weights.begin(), weights.end(), b.channel.begin() + static_cast<std::ptrdiff_t>(slot * 4));
            // Bump: the tilt's factor -bm times -mm's gain; normal: -bm, the x and y scale.
            b.range[slot * 2] = info.slot == MapSlot::Bump || info.slot == MapSlot::Normal ? 0.0f : map->base;
            b.range[slot * 2 + 1] = info.slot == MapSlot::Bump     ? map->bumpMultiplier * map->gain
                                    : info.slot == MapSlot::Normal ? map->bumpMultiplier
                                                                   : map->gain;
            if (info.slot == MapSlot::Dissolve && cutByAlpha) {
                b.hidden = false; // the shaders cut it texel by texel
            } else if (info.slot == MapSlot::Dissolve) {
                const auto& uploaded = textures_[0].find(map->path)->second;
                const bool cutOut = (uploaded.binaryChannels >> static_cast<int>(map->channel)) & 1;
                b.blended = b.blended || !cutOut;
                anyBlended_ = anyBlended_ || b.blended;
            }
        }
        anyHidden_ = anyHidden_ || b.hidden;
        anyMaterial = anyMaterial || b.mask != 0;
    }
    // Vertex colours are applied by the textured programs too (as a map of the colours is).
    return anyMaterial || model.hasVertexColours();
}

void SceneTextures::bind(int materialIndex, const MapUniforms& u) const {
    const MaterialBinding& b = bindings_[static_cast<std::size_t>(std::clamp(materialIndex, 0, kMaxMaterials - 1))];
    glUniform1i(u.mask, b.mask);
    glUniform1f(u.cutBelow, b.cutBelow);
    if (b.mask == 0) return;
    glUniform1i(u.texCoord1, b.texCoord1);
    glUniform4fv(u.transform, static_cast<GLsizei>(kSampledMapSlots), b.transform.data());
    glUniform2fv(u.rotation, static_cast<GLsizei>(kSampledMapSlots), b.rotation.data());
    glUniform4fv(u.channel, static_cast<GLsizei>(kSampledMapSlots), b.channel.data());
    glUniform2fv(u.range, static_cast<GLsizei>(kSampledMapSlots), b.range.data());
    for (std::size_t slot = 0; slot < kSampledMapSlots; ++slot) {
        if (!(b.mask & (1 << slot))) continue;
        const GLuint unit = static_cast<GLuint>(kFirstMapUnit) + static_cast<GLuint>(slot);
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, b.texture[slot]);
        glBindSampler(unit, b.clamp[slot] ? clamp_.id() : wrap_.id());
    }
    glActiveTexture(GL_TEXTURE0);
}

SceneTextures::Uploaded SceneTextures::uploaded(const std::string& path, bool colour) const {
    const auto& textures = textures_[colour ? 1 : 0];
    const auto it = textures.find(path);
    if (it == textures.end()) return {};
    return {it->second.texture.id(), it->second.width, it->second.height};
}

void SceneTextures::drawOpaqueParts(const DrawnModel& model, GLint materialIndexUniform, const MapUniforms* maps) const {
    if (maps) {
        model.drawParts(materialIndexUniform, [&](int material) {
            if (!opaque(material)) return false;
            bind(material, *maps);
            return true;
        });
        unbind();
    } else if (anyBlended_ || anyHidden_) {
        model.drawParts(materialIndexUniform, [&](int material) { return opaque(material); });
    } else {
        model.drawParts(materialIndexUniform);
    }
}

void SceneTextures::unbind() const {
    for (std::size_t slot = 0; slot < kSampledMapSlots; ++slot) {
        const GLuint unit = static_cast<GLuint>(kFirstMapUnit) + static_cast<GLuint>(slot);
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindSampler(unit, 0);
    }
    glActiveTexture(GL_TEXTURE0);
}

} // namespace phong

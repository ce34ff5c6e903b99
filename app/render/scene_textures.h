#pragma once
// The scene's texture maps on the GPU: each image uploaded once (with mipmaps; sRGB for colour
// maps, linear for scalar ones) however many materials name it, the memory they take counted and
// capped, and for each material the textures and uniforms its parts are drawn with
// (shaders/texture_maps.glsl). Images are read when a draw first needs them, through the
// core's TextureLibrary (the one the CPU reference samples); one that cannot be read, or would
// pass the cap, is a problem reported once, and the material is drawn without that map.
#include "drawn_model.h"
#include "gl_handle.h"

#include "phong/core/scene.h"
#include "phong/core/texture_image.h"

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace phong {

// The GPU memory all texture maps may take (with their mipmaps): a model naming 200 textures of
// 4096x4096 (18 GiB) gets what fits and a message, not an exhausted machine.
inline constexpr std::uint64_t kMaxTextureMemoryBytes = 1024ull * 1024ull * 1024ull;
// Units the maps are bound to: 2 + slot (0 and 1 hold the G-buffer's normals and depth).
inline constexpr GLint kFirstMapUnit = 2;
inline constexpr std::size_t kSampledMapSlots = 11; // every slot of kMapSlots: what texture_maps.glsl samples

// Where a program keeps texture_maps.glsl's uniforms (-1 where it has none).
struct MapUniforms {
    GLint mask = -1, texCoord1 = -1, transform = -1, rotation = -1, channel = -1, range = -1, cutBelow = -1;
    // Looks the uniforms up and points the map samplers at their units. Uses the program.
    static MapUniforms of(GLuint program);
};

class SceneTextures {
public:
    SceneTextures();

    // Brings every material's maps up to date for this draw (first use of an image reads and
    // uploads it) and returns whether any part is drawn with a map, or the model has vertex
    // colours: the textured programs are needed. A model without texture coordinates draws no maps (one problem says so).
    // `withMaps` false (the draw-the-maps toggle): no maps, only the materials' d decides which
    // parts are blended.
    bool update(const Scene& scene, const DrawnModel& model, bool withMaps = true);
    // Whether material `index` is drawn blended: d below 1, or a drawn map_d with values between
    // 0 and 1 (one whose texels are all 0 or 1 in its channel is a cut-out instead), or a part
    // drawn with it whose vertex colours' alpha is below 1; never with an alpha cutoff, which
    // makes every map_d (and the vertex alpha) a cut-out at the cutoff.
    bool blended(int index) const { return bindings_[static_cast<std::size_t>(index)].blended; }
    bool anyBlended() const { return anyBlended_; }
    // Whether material `index` draws nothing: an alpha cutoff above its d, and no drawn map_d.
    bool hidden(int index) const { return bindings_[static_cast<std::size_t>(index)].hidden; }
    // Drawn by the opaque passes: neither blended nor hidden.
    bool opaque(int index) const { return !blended(index) && !hidden(index); }
    // Whether material `index` (the renderer's material index) was drawn with a map last update().
    bool hasMaps(int index) const { return bindings_[static_cast<std::size_t>(index)].mask != 0; }
    // Every part that is not blended, each with its material index (and, with `maps`, the
    // program's texture_maps.glsl uniforms, its maps bound): what an opaque pass draws.
    void drawOpaqueParts(const DrawnModel& model, GLint materialIndexUniform, const MapUniforms* maps) const;
    // Binds the maps of material `index` and sets the program's map uniforms for it.
    void bind(int materialIndex, const MapUniforms& uniforms) const;
    void unbind() const;

    TextureLibrary& library() { return library_; }
    // The texture a draw uploaded for the map image at `path` (sRGB for a colour map), for the
    // Material panel's thumbnails; 0 when none was (not drawn yet, or it could not be read).
    struct Uploaded {
        GLuint texture = 0;
        int width = 0, height = 0;
    };
    Uploaded uploaded(const std::string& path, bool colour) const;
    std::uint64_t bytesUsed() const { return bytesUsed_; }
    // Whether a draw found the map image at `path` unusable (unreadable, or past the memory cap).
    bool unavailable(const std::string& path) const {
        return unavailable_[0].find(path) != unavailable_[0].end() || unavailable_[1].find(path) != unavailable_[1].end();
    }
    // Problems not yet reported ("material "wood": map_Kd "/x/wall.png": not a readable image: ...;
    // drawn without it"), each once; taking them empties the list.
    std::vector<std::string> takeProblems() { return std::exchange(problems_, {}); }
    // What a draw decided that a user may want to know and that is no problem ("material "x":
    // map_Bump "n.png" holds a normal map ...: drawn as norm"), each once.
    std::vector<std::string> takeNotes() { return std::exchange(notes_, {}); }
    // Drops every image and texture, so that a changed file is read again.
    void reload();

private:
    struct GpuTexture {
        gl::Texture texture;
        std::uint64_t bytes = 0;
        int width = 0, height = 0;
        int binaryChannels = 0; // bit per MapChannel: every texel is 0 or 1 there (a cut-out)
    };
    struct MaterialBinding {
        std::array<GLuint, kSampledMapSlots> texture{};
        std::array<bool, kSampledMapSlots> clamp{};
        int mask = 0;
        int texCoord1 = 0; // bit per slot: the map reads the second texture coordinates
        std::array<float, kSampledMapSlots * 4> transform{}, channel{};
        std::array<float, kSampledMapSlots * 2> range{};
        std::array<float, kSampledMapSlots * 2> rotation{}; // (cos, sin) per slot; (1, 0) for none
        bool blended = false;
        bool hidden = false;
        float cutBelow = 0.5f; // texture_maps.glsl's uCutBelow
    };
    // The texture of `map` for a colour or scalar slot; 0 (with a problem) when it cannot be had.
    GLuint textureFor(const std::string& material, const MapSlotInfo& slot, const TextureMap& map);
    void report(const std::string& key, const std::string& message);

    TextureLibrary library_;
    // By path, one map for the sRGB textures of colour maps and one for the linear ones of scalar
    // maps. Looked up with the material's own string: no allocation per frame.
    std::array<std::map<std::string, GpuTexture, std::less<>>, 2> textures_;
    std::array<std::set<std::string, std::less<>>, 2> unavailable_; // could not be read or would pass the cap
    std::uint64_t bytesUsed_ = 0;
    bool anyBlended_ = false;
    bool anyHidden_ = false;
    std::array<bool, kMaxMaterials> translucentVertices_{}; // per material, refreshed by update()
    std::array<MaterialBinding, kMaxMaterials> bindings_{};
    std::set<std::string> reported_;
    std::vector<std::string> problems_;
    std::vector<std::string> notes_;
    std::set<std::string, std::less<>> notedNormalMaps_; // materials whose map_Bump was noted as a normal map
    bool reportedNoTexcoords_ = false;
    gl::Sampler wrap_, clamp_;
    float maxAnisotropy_ = 1.0f;
};

} // namespace phong

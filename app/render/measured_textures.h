#pragma once
// The measured BRDFs of a scene's materials on the GPU (Material::measured): each table of the
// MeasuredLibrary as 90 layers of a 3D RGB32F texture, 180 x 90 texels a layer (phi_d across,
// theta_d down, theta_h the layer), tables one after another along z. The lighting pass reads
// it with texelFetch at MERL's bin, as the reference's lookup does (measured_brdf.h), so the
// two agree bin for bin. A table is uploaded once, when a material first names it; an edit that
// names no new one costs nothing here. At most kMaxMeasuredTables at once (17.5 MB each).
#include "gl_handle.h"

#include "phong/core/measured_library.h"
#include "phong/core/scene.h"

#include <memory>
#include <string>
#include <vector>

namespace phong {

inline constexpr int kMaxMeasuredTables = 4;
inline constexpr GLint kMeasuredUnit = 14; // after the shadow maps' unit

class MeasuredTextures {
public:
    explicit MeasuredTextures(std::shared_ptr<MeasuredLibrary> library = std::make_shared<MeasuredLibrary>())
        : library_(std::move(library)) {}

    // Makes sure every measured material of `scene` has its table on the GPU. A source that
    // cannot be read, or one past kMaxMeasuredTables, is a problem (said once) and that material
    // is drawn with its Phong lobes.
    void update(const Scene& scene);
    // The table `source` sits at (its first layer / 90), or -1 when it has none.
    int tableOf(const std::string& source) const;
    bool any() const { return !sources_.empty(); }
    void bind() const;

    // Reads tables from `library` from now on (one shared with the reference or another renderer).
    void useLibrary(std::shared_ptr<MeasuredLibrary> library) {
        library_ = std::move(library);
        sources_.clear();
        tables_.clear();
        refused_.clear();
        upload();
    }
    MeasuredLibrary& library() { return *library_; }
    const std::shared_ptr<MeasuredLibrary>& sharedLibrary() const { return library_; }
    std::vector<std::string> takeProblems() { return std::exchange(problems_, {}); }

private:
    void upload();

    std::shared_ptr<MeasuredLibrary> library_;
    std::vector<std::string> sources_;             // by table
    std::vector<std::shared_ptr<const MerlTable>> tables_;
    std::vector<std::string> refused_;             // sources already reported
    std::vector<std::string> problems_;
    gl::Texture texture_;
};

} // namespace phong

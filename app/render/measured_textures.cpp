#include "measured_textures.h"

#include "phong/core/diagnostics.h"

#include <algorithm>

namespace phong {

int MeasuredTextures::tableOf(const std::string& source) const {
    const auto it = std::find(sources_.begin(), sources_.end(), source);
    return it == sources_.end() ? -1 : static_cast<int>(it - sources_.begin());
}

void MeasuredTextures::update(const Scene& scene) {
    // The common case, every frame: each source named is on the GPU (or was refused). No allocation.
    const auto known = [&](const std::string& s) {
        return s.empty() || tableOf(s) >= 0 || std::find(refused_.begin(), refused_.end(), s) != refused_.end();
    };
    if (std::all_of(scene.materials.begin(), scene.materials.end(), [&](const auto& entry) { return known(entry.second.measured); }))
        return;
    // A new source: tables no material names any more make room first.
    for (std::size_t i = sources_.size(); i-- > 0;) {
        const bool used = std::any_of(scene.materials.begin(), scene.materials.end(),
                                      [&](const auto& entry) { return entry.second.measured == sources_[i]; });
        if (!used) {
            sources_.erase(sources_.begin() + static_cast<std::ptrdiff_t>(i));
            tables_.erase(tables_.begin() + static_cast<std::ptrdiff_t>(i));
        }
    }
    for (const auto& [id, material] : scene.materials) {
        const std::string& source = material.measured;
        if (known(source)) continue;
        if (sources_.size() == static_cast<std::size_t>(kMaxMeasuredTables)) {
            refused_.push_back(source);
            problems_.push_back("measured material " + quote(source, 200) + " (material " + quote(id) + "): more than " +
                                std::to_string(kMaxMeasuredTables) + " measured materials at once; drawn with its Phong lobes");
            continue;
        }
        try {
            tables_.push_back(library_->table(source));
            sources_.push_back(source);
        } catch (const InputError& e) {
            refused_.push_back(source);
            problems_.push_back(std::string(e.what()) + " (material " + quote(id) + " is drawn with its Phong lobes)");
        }
    }
    upload();
}

void MeasuredTextures::upload() {
    if (sources_.empty()) {
        texture_.reset();
        return;
    }
    if (!texture_) texture_ = gl::Texture::create();
    glBindTexture(GL_TEXTURE_3D, texture_.id());
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    const GLsizei layers = kMerlThetaHBins * static_cast<GLsizei>(sources_.size());
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB32F, kMerlPhiDBins, kMerlThetaDBins, layers, 0, GL_RGB, GL_FLOAT, nullptr);
    // MerlBin::index() order is phi_d fastest, then theta_d, then theta_h: x, y, z of the texture.
    for (std::size_t i = 0; i < tables_.size(); ++i)
        glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, kMerlThetaHBins * static_cast<GLint>(i), kMerlPhiDBins, kMerlThetaDBins,
                        kMerlThetaHBins, GL_RGB, GL_FLOAT, tables_[i]->values().data());
    glBindTexture(GL_TEXTURE_3D, 0);
}

void MeasuredTextures::bind() const {
    glActiveTexture(GL_TEXTURE0 + kMeasuredUnit);
    glBindTexture(GL_TEXTURE_3D, texture_ ? texture_.id() : 0);
    glActiveTexture(GL_TEXTURE0);
}

} // namespace phong

#pragma once
// Ngan, Durand and Matusik's published Blinn-Phong fits to the MERL materials (EGSR 2005), as the
// bbm project lists them (../shared/measured/SOURCES.md): one line a material,
//   NAME = Aggregate(Lambertian(albedo = [r, g, b]), NganBlinnPhong(albedo = [r, g, b], sharpness = n))
// and '#' comment lines. Read as albedo_d / pi + albedo_s (n + 2) / (2 pi) max(cos, 0)^n, the
// cosine R.V (bbm's reading) or N.H (measured_fit.h evaluates both).
#include "phong/core/measured_fit.h"

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace phong {

struct NganFit {
    glm::dvec3 diffuseAlbedo{0.0};
    glm::dvec3 specularAlbedo{0.0};
    double sharpness = 1.0;

    // The published numbers as a lobe BRDF with the half vector or the mirror direction.
    LobeBrdf brdf(bool halfVector) const;
};

// InputError naming the file, the line and what is wrong with it.
std::map<std::string, NganFit, std::less<>> parseNganFits(std::string_view text, const std::string& file);
std::map<std::string, NganFit, std::less<>> loadNganFits(const std::filesystem::path& path);

} // namespace phong

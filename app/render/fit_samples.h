#pragma once
// What a material fit is given (phong/core/material_fit.h): each covered pixel of the fitted
// material, the surface the renderer saw there (PhongRenderer::readSurfaces) and the reference's
// colour, where the mask lets it in. Shared by `--fit` and the window's Fit panel.
#include "image.h"
#include "phong_renderer.h"

#include "phong/core/material_fit.h"

#include <utility>
#include <vector>

namespace phong {

// A mask pixel lets its pixel in when it is brighter than mid-grey.
bool maskAdmits(const Image& mask, int x, int y);

struct FitPixels {
    std::vector<FitSample> samples;
    std::vector<std::pair<int, int>> positions; // each sample's column and row from the top
};
// `mask` may be null (every covered pixel). The reference (and mask) has the surfaces' size.
FitPixels fitPixels(const std::vector<PhongRenderer::SurfacePixel>& surfaces, int material, const Image& reference,
                    const Image* mask);

// The largest side the fit reads the scene's surfaces at. A larger reference (and its mask) is
// box-filtered down by a whole factor first, so an 8192x8192 reference costs what a 1024x1024
// one does (about 30 MB of surfaces and samples) instead of gigabytes.
inline constexpr int kMaxFitSide = 1024;
struct FitImages {
    Image reference, mask; // mask empty when none was given
    int factor = 1;        // each side divided by this
};
FitImages boundedFitImages(Image reference, Image mask);

// Why a fit's result may not be the material in the reference, or "": the reference's silhouette
// (its pixels unlike the scene's background) differs from the pixels the model covers in more
// than kMaxSilhouetteMismatch of them (the camera, the model or its transform differ; not
// checked with a mask, which says itself where the model is), or the fit's RMSE is over
// kMaxTrustedRmse/255, far above an 8-bit image's rounding (0.29/255) (the lights, the shading
// model or the output encoding differ, or the reference is not of one Phong material).
inline constexpr double kMaxSilhouetteMismatch = 0.05;
inline constexpr double kMaxTrustedRmse = 3.0;
std::string fitTrustWarning(const std::vector<PhongRenderer::SurfacePixel>& surfaces, const Scene& scene, const Image& reference,
                            const Image* mask, double rmse);

} // namespace phong

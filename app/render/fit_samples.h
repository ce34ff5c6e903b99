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

} // namespace phong

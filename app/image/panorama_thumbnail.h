#pragma once
// A panorama (an environment's image, linear radiance) as a small picture for the file browser:
// box-filtered down to `width` x width/2, exposed so its log-average luminance shows as 0.18
// (Reinhard et al.'s key, so a dim room and a bright noon both read), then PBR Neutral and sRGB,
// as a new scene displays light. Made once per file chosen, never per frame.
#include "image.h"

#include "phong/core/environment.h"

namespace phong {

Image panoramaThumbnail(const EnvironmentImage& panorama, int width = 256);

} // namespace phong

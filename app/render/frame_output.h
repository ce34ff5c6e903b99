#pragma once
// Where a drawn frame goes: into an image, or onto the window's own framebuffer.
#include "offscreen_target.h"
#include "phong_renderer.h"

namespace phong {

struct Image;

// Draws `scene` into a new offscreen target of the given size and reads it back. For viewport
// screenshots at a size other than the window's.
void renderToImage(PhongRenderer& renderer, const Scene& scene, int width, int height, int samples,
                   const DrawOptions& options, Image& image);

// Clears the window's framebuffer (width x height) to the colour behind the panels, before the
// viewport (ViewportRenderer) and the UI are drawn onto it.
void clearWindow(int width, int height);
// Reads the window framebuffer's back buffer, row 0 at the top (window screenshots).
void readWindowPixels(int width, int height, Image& image);
// Makes the window's own framebuffer the draw target again.
void bindWindowFramebuffer(int width, int height);

} // namespace phong

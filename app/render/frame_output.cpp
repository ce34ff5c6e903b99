#include "frame_output.h"

#include "image.h"

#include <algorithm>

namespace phong {

void renderToImage(PhongRenderer& renderer, const Scene& scene, int width, int height, int samples,
                   const DrawOptions& options, Image& image) {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    const OffscreenTarget target(width, height, std::min(samples, static_cast<int>(maxSamples)));
    renderer.draw(scene, target.renderTarget(), options);
    target.read(image);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void readWindowPixels(int width, int height, Image& image) {
    if (image.width != width || image.height != height) image = Image(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
    flipRows(image);
}

void clearWindow(int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(0.06f, 0.06f, 0.07f, 1.0f); // behind the panels, where no viewport is
    glClear(GL_COLOR_BUFFER_BIT);
}

void bindWindowFramebuffer(int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
}

} // namespace phong

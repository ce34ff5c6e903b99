// The floor under the headless mode's start-up: a bare surfaceless EGL context (the same
// EglContext the editor uses) that clears a 64x64 framebuffer and reads it back, then exits.
// tests/bench/startup_compare.sh times it against `phong-editor --headless --render`.
#include "egl_context.h"
#include "gl_handle.h"

#include <cstdio>
#include <vector>

int main() {
    try {
        const phong::EglContext context;
        constexpr int kSide = 64;
        const auto framebuffer = phong::gl::Framebuffer::create();
        const auto colour = phong::gl::Renderbuffer::create();
        glBindRenderbuffer(GL_RENDERBUFFER, colour.id());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kSide, kSide);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
        glViewport(0, 0, kSide, kSide);
        glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        std::vector<unsigned char> pixels(kSide * kSide * 4);
        glReadPixels(0, 0, kSide, kSide, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        return pixels[0] == 26 ? 0 : 1; // 0.1 * 255, rounded
    } catch (const std::exception& e) {
        std::fprintf(stderr, "egl_startup_bench: %s\n", e.what());
        return 2;
    }
}

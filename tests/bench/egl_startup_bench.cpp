// The floor under the headless mode's start-up: a bare surfaceless EGL context (the same
// EglContext the editor uses) that clears a 64x64 framebuffer and reads it back, then exits.
// With --draw it also compiles the smallest program there is (a constant colour) and draws one
// triangle with it before reading back: the floor for anything that shades, since the first
// compile and the first draw start Mesa's GLSL compiler and llvmpipe's JIT, which a clear alone
// never does. tests/bench/startup_compare.sh times both against `phong-editor --headless --render`.
//   egl_startup_bench [--draw]
#include "egl_context.h"
#include "gl_handle.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace {

constexpr int kSide = 64;

GLuint compiled(GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) throw std::runtime_error("the trivial shader did not compile");
    return shader;
}

// One triangle over the whole framebuffer in a constant colour, from gl_VertexID alone.
void drawOneTriangle() {
    const phong::gl::Shader vertex(compiled(GL_VERTEX_SHADER, "#version 330 core\n"
                                                              "void main() {\n"
                                                              "    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);\n"
                                                              "    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n"
                                                              "}\n"));
    const phong::gl::Shader fragment(compiled(GL_FRAGMENT_SHADER, "#version 330 core\n"
                                                                  "out vec4 colour;\n"
                                                                  "void main() { colour = vec4(0.4, 0.5, 0.6, 1.0); }\n"));
    const auto program = phong::gl::Program::create();
    glAttachShader(program.id(), vertex.id());
    glAttachShader(program.id(), fragment.id());
    glLinkProgram(program.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) throw std::runtime_error("the trivial program did not link");
    const auto vertexArray = phong::gl::VertexArray::create();
    glUseProgram(program.id());
    glBindVertexArray(vertexArray.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
}

} // namespace

int main(int argc, char** argv) {
    const bool draw = argc > 1 && std::strcmp(argv[1], "--draw") == 0;
    try {
        const phong::EglContext context;
        const auto framebuffer = phong::gl::Framebuffer::create();
        const auto colour = phong::gl::Renderbuffer::create();
        glBindRenderbuffer(GL_RENDERBUFFER, colour.id());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kSide, kSide);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
        glViewport(0, 0, kSide, kSide);
        glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        if (draw) drawOneTriangle();
        std::vector<unsigned char> pixels(kSide * kSide * 4);
        glReadPixels(0, 0, kSide, kSide, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        return pixels[0] == (draw ? 102 : 26) ? 0 : 1; // 0.4 or 0.1 of 255, rounded
    } catch (const std::exception& e) {
        std::fprintf(stderr, "egl_startup_bench: %s\n", e.what());
        return 2;
    }
}

#pragma once
// A linked GLSL program. Uniform locations are looked up by the caller once, after linking.
#include "gl_handle.h"

#include <string>
#include <vector>

namespace phong {

class ShaderProgram {
public:
    // Compiles and links; RenderError with the compiler's log (naming `label` and the files) on failure.
    ShaderProgram(const std::string& label, const std::string& vertexSource, const std::string& fragmentSource,
                  const std::vector<std::string>& vertexFiles, const std::vector<std::string>& fragmentFiles);

    GLuint id() const { return program_.id(); }
    GLint uniform(const char* name) const { return glGetUniformLocation(program_.id(), name); }
    void use() const { glUseProgram(program_.id()); }

private:
    gl::Program program_;
};

} // namespace phong

#include "shader_program.h"

#include "render_error.h"

namespace phong {
namespace {

// The compiler's or linker's message for a shader or program object.
std::string infoLog(GLuint id, void (*getiv)(GLuint, GLenum, GLint*), void (*getLog)(GLuint, GLsizei, GLsizei*, GLchar*)) {
    GLint length = 0;
    getiv(id, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    getLog(id, length, nullptr, log.data());
    return log.c_str();
}

gl::Shader compile(GLenum stage, const std::string& source, const std::string& label, const std::vector<std::string>& files) {
    gl::Shader shader(glCreateShader(stage));
    const char* text = source.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        const std::string log = infoLog(shader.id(), glGetShaderiv, glGetShaderInfoLog);
        std::string legend;
        for (std::size_t i = 0; i < files.size(); ++i) legend += " " + std::to_string(i) + "=" + files[i];
        throw RenderError(label + ": " + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                          " shader does not compile (file numbers:" + legend + "):\n" + log);
    }
    return shader;
}

} // namespace

ShaderProgram::ShaderProgram(const std::string& label, const std::string& vertexSource, const std::string& fragmentSource,
                             const std::vector<std::string>& vertexFiles, const std::vector<std::string>& fragmentFiles) {
    const gl::Shader vertex = compile(GL_VERTEX_SHADER, vertexSource, label, vertexFiles);
    const gl::Shader fragment = compile(GL_FRAGMENT_SHADER, fragmentSource, label, fragmentFiles);
    program_ = gl::Program::create();
    glAttachShader(program_.id(), vertex.id());
    glAttachShader(program_.id(), fragment.id());
    glLinkProgram(program_.id());
    glDetachShader(program_.id(), vertex.id());
    glDetachShader(program_.id(), fragment.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE)
        throw RenderError(label + ": program does not link:\n" + infoLog(program_.id(), glGetProgramiv, glGetProgramInfoLog));
}

} // namespace phong

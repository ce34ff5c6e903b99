#include "shader_source.h"

#include "embedded_shaders.h"
#include "render_error.h"

#include "phong/core/diagnostics.h"
#include "phong/core/input_file.h"

namespace phong {

std::string ShaderSource::text(const std::string& name) const {
    if (fromDisk()) {
        try {
            return readInputFile(folder_ / name, InputKind::Shader);
        } catch (const InputError& e) {
            throw RenderError(std::string(e.what()) + " (shader file)");
        }
    }
    for (const shaders::EmbeddedShader& file : shaders::embedded())
        if (file.name == name) return file.source;
    throw RenderError("no embedded shader named " + name);
}

std::string ShaderSource::compose(const std::vector<std::string>& defines, const std::vector<std::string>& files) const {
    std::string out = "#version 330 core\n";
    for (const std::string& d : defines) out += "#define " + d + "\n";
    int fileNumber = 0;
    for (const std::string& f : files) {
        out += "#line 1 " + std::to_string(fileNumber++) + "\n"; // the message's file number: index in `files`
        out += text(f);
        out += "\n";
    }
    return out;
}

} // namespace phong

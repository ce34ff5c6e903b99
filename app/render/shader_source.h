#pragma once
// Where GLSL text comes from: the copies embedded at build time (the default, so the program runs
// from any folder) or, for shader development, the files of a folder read again on reload().
#include <filesystem>
#include <string>
#include <vector>

namespace phong {

class ShaderSource {
public:
    ShaderSource() = default; // embedded
    explicit ShaderSource(std::filesystem::path folder) : folder_(std::move(folder)) {}

    // The text of `name` ("phong.frag"); RenderError when it cannot be found.
    std::string text(const std::string& name) const;
    bool fromDisk() const { return !folder_.empty(); }

    // "#version 330 core", then one #define per entry, then the files in order, with #line
    // markers so compiler messages point into the right file.
    std::string compose(const std::vector<std::string>& defines, const std::vector<std::string>& files) const;

private:
    std::filesystem::path folder_;
};

} // namespace phong

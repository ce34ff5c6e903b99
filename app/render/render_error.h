#pragma once
#include <stdexcept>

namespace phong {

// A failure of the GL side: a shader that does not compile, an incomplete framebuffer.
class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace phong

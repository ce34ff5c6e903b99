#pragma once
// Small queries and waits on the current GL context, for code outside the renderer.
#include <string>

namespace phong {

// "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)" for the current context.
std::string glContextDescription();

// Blocks until the GL has finished all work issued so far (glFinish): for timing frames.
void waitForGpu();

} // namespace phong

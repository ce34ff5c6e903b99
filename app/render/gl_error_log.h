#pragma once
// The GL errors of the current context, as the driver reports them through KHR_debug (core
// since GL 4.3, in Mesa's llvmpipe): a GL error becomes a reported failure instead of a silently
// wrong image. Messages are delivered synchronously, inside the failing call, and collected here;
// the owner checks them after each frame. Other debug messages (performance hints) are ignored.
#include <string>
#include <vector>

namespace phong {

class GlErrorLog {
public:
    // Installs the callback on the current context. Without KHR_debug, available() is false and
    // errors are picked up by glGetError in take() instead (the first one only, as GL keeps it).
    GlErrorLog();
    ~GlErrorLog();
    GlErrorLog(const GlErrorLog&) = delete;
    GlErrorLog& operator=(const GlErrorLog&) = delete;

    bool usesDebugOutput() const { return debugOutput_; }
    // The errors since the last call, oldest first; empty when there were none.
    std::vector<std::string> take();
    // RenderError "GL error during WHAT: ..." when there were errors since the last call.
    void throwIfAny(const std::string& what);

private:
    void add(std::string message);

    std::vector<std::string> errors_;
    bool debugOutput_ = false;
    friend struct GlErrorLogCallback;
};

} // namespace phong

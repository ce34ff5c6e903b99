#pragma once
// A windowless GL context for renderer tests. Made once per test program; the tests skip, with
// the reason, only where no EGL display exists at all. Any GL error a test raises fails it
// (KHR_debug, after Magnum's MAGNUM_VERIFY_NO_GL_ERROR), with the driver's message.
#include "egl_context.h"
#include "gl_error_log.h"
#include "render_error.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace phong::test {

class GlTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (context() || !skipReason().empty()) return;
        try {
            context() = std::make_unique<EglContext>();
            errorLog() = std::make_unique<GlErrorLog>();
        } catch (const RenderError& e) {
            skipReason() = e.what();
        }
    }
    void SetUp() override {
        if (!context()) GTEST_SKIP() << "no OpenGL context: " << skipReason();
        errorLog()->take(); // a test answers for its own errors only
    }
    void TearDown() override {
        if (!errorLog()) return;
        const std::vector<std::string> errors = errorLog()->take();
        EXPECT_TRUE(errors.empty()) << errors.size() << " GL errors, the first: " << errors.front();
    }
    // The errors raised so far in this test (and forgets them): for tests that expect one.
    static std::vector<std::string> takeGlErrors() { return errorLog()->take(); }

private:
    static std::unique_ptr<EglContext>& context() {
        static std::unique_ptr<EglContext> c; // one per test program, as GL contexts are per thread
        return c;
    }
    static std::unique_ptr<GlErrorLog>& errorLog() {
        static std::unique_ptr<GlErrorLog> log;
        return log;
    }
    static std::string& skipReason() {
        static std::string reason;
        return reason;
    }
};

} // namespace phong::test

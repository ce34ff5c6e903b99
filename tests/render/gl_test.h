#pragma once
// A windowless GL context for renderer tests. Made once per test program; the tests skip, with
// the reason, only where no EGL display exists at all.
#include "egl_context.h"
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
        } catch (const RenderError& e) {
            skipReason() = e.what();
        }
    }
    void SetUp() override {
        if (!context()) GTEST_SKIP() << "no OpenGL context: " << skipReason();
    }

private:
    static std::unique_ptr<EglContext>& context() {
        static std::unique_ptr<EglContext> c; // one per test program, as GL contexts are per thread
        return c;
    }
    static std::string& skipReason() {
        static std::string reason;
        return reason;
    }
};

} // namespace phong::test

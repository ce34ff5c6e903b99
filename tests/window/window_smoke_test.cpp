// The real GLFW window under an Xvfb server this test starts itself: it opens, draws, writes a
// screenshot in which the panels and the sphere are visible, and quits.
#include "image.h"
#include "support/test_paths.h"
#include "xvfb_server.h"

#include <cstdio>
#include <sys/stat.h>
#include <gtest/gtest.h>
#include <sstream>

using namespace phong;
using phong::test::TempDir;

namespace {

const std::string kEditor = PHONG_EDITOR_BINARY;

int brightPixels(const Image& image, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (p[0] > 170 && p[1] > 170 && p[2] > 170) ++n;
        }
    return n;
}

// The default sphere's lit red (kd Od with Od = (0.8, 0.2, 0.2)), unlike the grey panels.
int sphereRedPixels(const Image& image) {
    int n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (p[0] > 90 && p[1] < 80 && p[0] > p[2] + 40) ++n;
        }
    return n;
}

} // namespace

TEST(WindowSmoke, OpensDrawsShowsThePanelsAndTheSphereAndQuits) {
    phong::test::XvfbServer xvfb(1400, 900);
    if (!xvfb.ok()) GTEST_SKIP() << xvfb.error();
    TempDir home;
    const std::string shot = (home / "window.png").string();
    const int status = phong::test::runWithDisplay(
        xvfb.display(), home.path().string(), {kEditor, "--fresh", "--screenshot", shot, "--quit-after-frames", "6"});
    ASSERT_EQ(status, 0);
    const Image image = readPng(shot);
    ASSERT_EQ(image.width, 1320);
    ASSERT_EQ(image.height, 820);
    // Found wherever the layout puts things, not at fixed coordinates:
    // the sphere: lit red pixels where the panels leave the viewport open;
    EXPECT_GT(sphereRedPixels(image), 5000);
    // the panels: their labels, light text on dark panels.
    EXPECT_GT(brightPixels(image, 0, 18, image.width, image.height), 1500);
    // The menu bar along the top.
    EXPECT_GT(brightPixels(image, 0, 0, 200, 18), 20);
    // The imgui.ini layout went under XDG_CONFIG_HOME.
    EXPECT_TRUE(std::filesystem::exists(home / "config" / "phong-editor" / "imgui.ini"));
}

TEST(WindowSmoke, TheFrameLogHasALineForEveryFrameDrawn) {
    phong::test::XvfbServer xvfb(1400, 900);
    if (!xvfb.ok()) GTEST_SKIP() << xvfb.error();
    TempDir home;
    const std::string log = (home / "frames.csv").string();
    ASSERT_EQ(phong::test::runWithDisplay(xvfb.display(), home.path().string(),
                                          {kEditor, "--fresh", "--frame-log", log, "--quit-after-frames", "7"}),
              0);
    std::istringstream lines(phong::test::readText(log));
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "t_s,ms");
    int frames = 0;
    double lastStart = -1.0;
    while (std::getline(lines, line)) {
        double t = 0.0, ms = 0.0;
        ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &t, &ms), 2) << line;
        EXPECT_GE(t, lastStart); // in order
        EXPECT_GT(ms, 0.0);
        lastStart = t;
        ++frames;
    }
    EXPECT_EQ(frames, 7);
}

TEST(WindowSmoke, OpensAFileGivenOnTheCommandLine) {
    phong::test::XvfbServer xvfb(1400, 900);
    if (!xvfb.ok()) GTEST_SKIP() << xvfb.error();
    TempDir home;
    const std::string shot = (home / "window.png").string();
    const std::string model = (phong::test::fixtures() / "obj" / "ngon_faces.obj").string();
    ASSERT_EQ(phong::test::runWithDisplay(xvfb.display(), home.path().string(),
                                          {kEditor, "--fresh", model, "--screenshot", shot, "--quit-after-frames", "6"}),
              0);
    // The last scene is kept on disk, with the model that was opened.
    const std::string last = phong::test::readText(home / "state" / "phong-editor" / "last-scene.json");
    EXPECT_NE(last.find("ngon_faces.obj"), std::string::npos) << last;
}

TEST(WindowSmoke, TheWindowOpensAtTheSizeItWasLeftAt) {
    phong::test::XvfbServer xvfb(1400, 900);
    if (!xvfb.ok()) GTEST_SKIP() << xvfb.error();
    TempDir home;
    ASSERT_EQ(phong::test::runWithDisplay(xvfb.display(), home.path().string(),
                                          {kEditor, "--fresh", "--window-size", "900x640", "--quit-after-frames", "3"}),
              0);
    const std::filesystem::path saved = home / "config" / "phong-editor" / "workspace.json";
    ASSERT_TRUE(std::filesystem::exists(saved));
    const std::string shot = (home / "again.png").string();
    ASSERT_EQ(phong::test::runWithDisplay(xvfb.display(), home.path().string(),
                                          {kEditor, "--fresh", "--screenshot", shot, "--quit-after-frames", "6"}),
              0);
    const Image image = readPng(shot);
    EXPECT_EQ(image.width, 900);
    EXPECT_EQ(image.height, 640);
}

// ImGui's own fopen would block on a FIFO: the window starts anyway, says so and leaves it a FIFO.
TEST(WindowSmoke, StartsWhenImguiIniIsAFifo) {
    phong::test::XvfbServer xvfb(1400, 900);
    if (!xvfb.ok()) GTEST_SKIP() << xvfb.error();
    TempDir home;
    const std::filesystem::path config = home / "config" / "phong-editor";
    std::filesystem::create_directories(config);
    ASSERT_EQ(::mkfifo((config / "imgui.ini").c_str(), 0600), 0);
    const std::string shot = (home / "window.png").string();
    ASSERT_EQ(phong::test::runWithDisplay(xvfb.display(), home.path().string(),
                                          {kEditor, "--fresh", "--screenshot", shot, "--quit-after-frames", "6"}),
              0);
    EXPECT_TRUE(std::filesystem::exists(shot));
    EXPECT_EQ(std::filesystem::status(config / "imgui.ini").type(), std::filesystem::file_type::fifo);
}

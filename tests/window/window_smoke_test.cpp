// The real GLFW window under an Xvfb server this test starts itself: it opens, draws, writes a
// screenshot in which the panels and the sphere are visible, and quits.
#include "image.h"
#include "support/test_paths.h"
#include "xvfb_server.h"

#include <gtest/gtest.h>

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
    // The sphere: red where the panels leave the viewport open.
    const std::uint8_t* centre = image.pixel(690, 400);
    EXPECT_GT(centre[0], 90);
    EXPECT_LT(centre[1], 80);
    EXPECT_GT(centre[0], centre[2] + 40);
    // The Material panel: its labels are light text on the dark panel at the top left.
    EXPECT_GT(brightPixels(image, 10, 30, 340, 320), 300);
    // The menu bar along the top.
    EXPECT_GT(brightPixels(image, 0, 0, 200, 18), 20);
    // The imgui.ini layout went under XDG_CONFIG_HOME.
    EXPECT_TRUE(std::filesystem::exists(home / "config" / "phong-editor" / "imgui.ini"));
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

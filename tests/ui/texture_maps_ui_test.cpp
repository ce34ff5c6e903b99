// The Material panel's texture maps, driven as a user drives them: a map's row with its image as
// the viewport draws it, a missing file marked on the material and in the message bar, Replace
// through the file browser, Remove, an option drag as one undo step, an image dropped on a row
// (or anywhere: map_Kd), and the toggle that shows the materials without their maps.
#include "file_actions.h"
#include "image.h"
#include "panels.h"
#include "render/gl_test.h"
#include "support/test_paths.h"
#include "ui_harness.h"

#include "phong/core/scene_json.h"
#include "phong/core/session.h"

#include <gtest/gtest.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::UiHarness;

namespace {

class TextureMapsUiTest : public phong::test::UiTest {
protected:
    void SetUp() override {
        UiTest::SetUp();
        if (IsSkipped()) return;
        // A 4x4 image with a red left half and a blue right half, made here.
        Image halves(4, 4);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) halves.pixel(x, y)[x < 2 ? 0 : 2] = 255;
        writePng(home / "halves.png", halves);
        openPrimitive(c(), Primitive::Plane);
        h().frame(2);
        h().show(PanelId::Material);
    }
    const std::optional<TextureMap>& map(MapSlot slot) { return h().scene().material().maps[slot]; }
};

} // namespace

TEST_F(TextureMapsUiTest, AnImageDroppedOnTheWindowBecomesTheDiffuseMapInOneUndoStep) {
    const Image before = h().viewport(64, 64);
    const std::size_t steps = c().document.history().cursor();
    openFile(c(), home / "halves.png"); // what a drop does, with no map row under the cursor
    h().frame(2);
    ASSERT_TRUE(map(MapSlot::Diffuse));
    EXPECT_EQ(map(MapSlot::Diffuse)->path, (home / "halves.png").string());
    EXPECT_EQ(c().document.history().cursor(), steps + 1);
    const Image mapped = h().viewport(64, 64);
    EXPECT_NE(mapped.rgb, before.rgb) << "the viewport draws the map";
    h().scrollIntoView("map_Kd.remove");
    EXPECT_TRUE(h().rects().count("map_Kd.remove")) << "the row shows the map";
    c().document.undo();
    h().frame();
    EXPECT_FALSE(map(MapSlot::Diffuse));
}

TEST_F(TextureMapsUiTest, AnImageDroppedOnAMapRowGoesToThatMap) {
    h().scrollIntoView("map_Ks.add");
    const WidgetRect add = h().rect("map_Ks.add");
    // The window sets the slot from the cursor at the drop (mapSlotAt); the rows are those drawn.
    c().hoveredMapSlot = c().mapSlotAt(add.centre());
    ASSERT_EQ(c().hoveredMapSlot, MapSlot::Specular);
    openFile(c(), home / "halves.png");
    h().frame();
    EXPECT_TRUE(map(MapSlot::Specular));
    EXPECT_FALSE(map(MapSlot::Diffuse));
}

TEST_F(TextureMapsUiTest, AMissingImageIsMarkedOnTheMaterialAndSaidInTheMessageBar) {
    assignTextureMap(c(), home / "nowhere.png", MapSlot::Diffuse);
    h().frame();
    h().drawViewportAsWindow(); // the viewport's draw finds the file missing, as the window's does
    h().frame(2);
    h().scrollIntoView("map_Kd.missing");
    EXPECT_TRUE(h().rects().count("map_Kd.missing")) << "the row shows the missing mark";
    EXPECT_TRUE(h().rects().count("materials.default.map_missing")) << "the materials list marks the material";
    bool said = false;
    for (const Message& m : c().messages)
        said = said || (m.level == Message::Level::Warning && m.text.find("nowhere.png") != std::string::npos &&
                        m.text.find("no such file") != std::string::npos);
    EXPECT_TRUE(said) << "the message bar names the file";
    // The scene keeps the map: Replace (through the browser) or Remove are the user's to choose.
    ASSERT_TRUE(map(MapSlot::Diffuse));
    h().click("map_Kd.remove");
    EXPECT_FALSE(map(MapSlot::Diffuse));
}

TEST_F(TextureMapsUiTest, AMapBumpHoldingANormalMapSaysSoOnItsRowAndInTheMessageBar) {
    Image flat(4, 4); // every texel the flat normal (0, 0, 1): rgb 128, 128, 255
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) flat.pixel(x, y)[0] = flat.pixel(x, y)[1] = 128, flat.pixel(x, y)[2] = 255;
    writePng(home / "flat-normal.png", flat);
    assignTextureMap(c(), home / "flat-normal.png", MapSlot::Bump);
    h().frame();
    h().drawViewportAsWindow();
    h().frame(2);
    h().scrollIntoView("bump.normal_map");
    EXPECT_TRUE(h().rects().count("bump.normal_map")) << "the row says the bump map is drawn as norm";
    bool said = false;
    for (const Message& m : c().messages)
        said = said || (m.level == Message::Level::Info && m.text.find("holds a normal map") != std::string::npos);
    EXPECT_TRUE(said) << "the message bar says it, as information";
    // A height map's row says it is one.
    assignTextureMap(c(), home / "halves.png", MapSlot::Bump);
    h().frame();
    h().drawViewportAsWindow();
    h().frame(2);
    EXPECT_FALSE(h().rects().count("bump.normal_map"));
}

TEST_F(TextureMapsUiTest, ReplaceBrowsesForAnImageAndKeepsTheOptions) {
    assignTextureMap(c(), home / "nowhere.png", MapSlot::Diffuse);
    TextureMap withOptions = *map(MapSlot::Diffuse);
    withOptions.scale = {2.0f, 2.0f};
    c().execute(std::make_unique<SetPropertyCommand>("materials.default.map_Kd", toJson(withOptions)));
    h().frame(2);
    h().scrollIntoView("map_Kd.replace");
    h().click("map_Kd.replace");
    h().frame(2);
    EXPECT_EQ(c().fileBrowser.purpose.id, BrowseFor::TextureMap);
    const std::optional<std::filesystem::path> chosen = [&] {
        c().fileBrowser.text = (home / "halves.png").string();
        return c().fileBrowser.submit();
    }();
    ASSERT_TRUE(chosen);
    assignTextureMap(c(), *chosen, c().browsingMapSlot); // what the dialog does with the choice
    h().frame();
    ASSERT_TRUE(map(MapSlot::Diffuse));
    EXPECT_EQ(map(MapSlot::Diffuse)->path, (home / "halves.png").string());
    EXPECT_EQ(map(MapSlot::Diffuse)->scale, glm::vec2(2.0f, 2.0f)) << "Replace keeps the map's options";
}

TEST_F(TextureMapsUiTest, AnOptionDragIsOneUndoStepAndOneRecordedEvent) {
    assignTextureMap(c(), home / "halves.png", MapSlot::Diffuse);
    h().frame(2);
    h().scrollIntoView("map_Kd.options");
    h().click("map_Kd.options");
    h().frame();
    c().document.startRecording();
    const std::size_t steps = c().document.history().cursor();
    h().scrollIntoView("map_Kd.offset");
    h().dragAcross("map_Kd.offset", 0.2f, 0.4f);
    h().frame();
    EXPECT_NE(map(MapSlot::Diffuse)->offset, glm::vec2(0.0f));
    EXPECT_EQ(c().document.history().cursor(), steps + 1);
    ASSERT_EQ(c().document.recording().events.size(), 1u);
    EXPECT_EQ(c().document.recording().events[0].toJson({})["path"], "materials.default.map_Kd");
}

TEST_F(TextureMapsUiTest, TheToggleShowsTheMaterialWithoutItsMaps) {
    assignTextureMap(c(), home / "halves.png", MapSlot::Diffuse);
    h().frame(2);
    const Image mapped = h().drawViewportAsWindow();
    h().scrollIntoView("material.draw_maps");
    h().click("material.draw_maps");
    h().frame();
    EXPECT_FALSE(c().viewport.drawMaps);
    const Image without = h().drawViewportAsWindow();
    EXPECT_NE(mapped.rgb, without.rgb);
    EXPECT_TRUE(map(MapSlot::Diffuse)) << "a view option: the material keeps its map";
}

// Input written by an adversary: nesting that would overflow the stack, integers that do not
// fit, names that are not UTF-8, terminal escapes in values, floats that only a double can hold.
#include "phong/core/diagnostics.h"
#include "phong/core/json_place.h"
#include "phong/core/mesh.h"
#include "phong/core/preset.h"
#include "phong/core/scene_json.h"
#include "phong/core/session.h"
#include "support/input_error.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

namespace phong {
namespace {

using test::TempDir;
using test::writeText;

using test::inputErrorOf;

TEST(HostileJson, NestingIsCappedWithTheKeyPath) {
    // A million-deep value in a set event overflowed the stack (SIGSEGV).
    const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
    const std::string text = R"({"format":"phong-session","version":1,"events":[{"op":"set","path":"material.kd","value":)" +
                             deep + "}]}";
    const std::string error = inputErrorOf([&] { parseJsonText(text, "deep.json"); });
    EXPECT_EQ(error.rfind("deep.json: events[0].value", 0), 0u) << error.substr(0, 200);
    EXPECT_NE(error.find("nested more than 64 deep"), std::string::npos) << error.substr(0, 200);
    EXPECT_LT(error.size(), 400u);
    // Exactly the cap is fine; braces inside strings do not count.
    const std::string atCap = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
    EXPECT_NO_THROW(parseJsonText(atCap, "ok.json"));
    EXPECT_NO_THROW(parseJsonText(R"({"name": "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\"["})", "s.json"));
    EXPECT_NE(inputErrorOf([&] { parseJsonText("[" + atCap + "]", "over.json"); }).find("over.json: [0]"), std::string::npos);
}

TEST(HostileJson, IntegersThatDoNotFitAreRefused) {
    const JsonContext context{"v.json", {}, nullptr};
    const Json big = Json::parse(R"({"format":"phong-session","version":4294967297})");
    EXPECT_NE(inputErrorOf([&] { sessionFromJson(big, context); }).find("version: 4294967297 is too large"), std::string::npos);
    const Json negative = Json::parse(R"({"format":"phong-session","version":-4294967295})");
    EXPECT_NE(inputErrorOf([&] { sessionFromJson(negative, context); }).find("too large"), std::string::npos);
    const Json huge = Json::parse(R"({"format":"phong-session","version":18446744073709551615})");
    EXPECT_NE(inputErrorOf([&] { sessionFromJson(huge, context); }).find("too large"), std::string::npos);
}

TEST(HostileJson, NamesThatAreNotUtf8SaveAndRestore) {
    TempDir dir;
    Material m;
    m.name = "caf\xe9 \xff\xfe"; // Latin-1, as an old MTL or file name may be
    savePreset(dir / "p.json", m);
    const std::string text = test::readText(dir / "p.json");
    EXPECT_NE(text.find(R"("name": {)"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("hex": "636166e920fffe")"), std::string::npos) << text;
    EXPECT_EQ(loadPreset(dir / "p.json").name, m.name);

    // A model path that is not UTF-8, through a session save and load (the autosave's path).
    const std::string objName = "mod\xe8le.obj";
    writeText(dir / objName, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    Session session;
    session.scene.material() = m;
    session.scene.model.filePath = (dir / objName).string();
    saveSession(dir / "s.json", session);
    const Session back = loadSession(dir / "s.json");
    EXPECT_EQ(back.scene.material().name, m.name);
    EXPECT_EQ(back.scene.model.filePath, (dir / objName).string());
    // Plain UTF-8 names stay plain strings: files stay readable and older builds read them.
    Material plain;
    plain.name = "Émeraude";
    EXPECT_TRUE(toJson(plain)["name"].is_string());
}

TEST(HostileJson, HexNamesAreCheckedWhenRead) {
    const JsonContext context{"h.json", {}, nullptr};
    const Place place(context, "name");
    EXPECT_EQ(readText(Json::parse(R"({"hex":"41ff"})"), place), "A\xff");
    EXPECT_NE(inputErrorOf([&] { readText(Json::parse(R"({"hex":"4"})"), place); }).find("even number"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { readText(Json::parse(R"({"hex":"zz"})"), place); }).find("not a hex digit"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { readText(Json::parse(R"({"hex":"41","x":1})"), place); }).find("expected a string"),
              std::string::npos);
}

TEST(HostileJson, MessagesEscapeControlCharactersAndCutLongValues) {
    EXPECT_EQ(quote("red\x1b[31m\x07"), "\"red\\x1b[31m\\x07\"");
    EXPECT_EQ(quote("\xff"), "\"\\xff\"");
    EXPECT_EQ(quote("Émeraude"), "\"Émeraude\"");
    EXPECT_EQ(quote(std::string(1000000, 'a')).size(), 80u + 2u + 3u);
    EXPECT_EQ(printable("one\ntwo\r\x1b]0;title\x07"), "one\ntwo\\x0d\\x1b]0;title\\x07");
    // A file's value in a real message: an unknown shading name with an escape sequence, 1 MB long.
    const JsonContext context{"s.json", {}, nullptr};
    const std::string evil = "\x1b[2J" + std::string(1000000, 'x');
    const Json scene = Json{{"shading", evil}};
    const std::string error = inputErrorOf([&] { sceneFromJson(scene, Place(context, "scene")); });
    EXPECT_EQ(error.find('\x1b'), std::string::npos);
    EXPECT_LT(error.size(), 300u) << error.substr(0, 300);
    EXPECT_NE(error.find("\\x1b[2J"), std::string::npos) << error.substr(0, 300);
}

TEST(Messages, ACountTakesItsNounInTheSingularOnlyForOne) {
    EXPECT_EQ(counted(1, "part"), "1 part");
    EXPECT_EQ(counted(0, "part"), "0 parts");
    EXPECT_EQ(counted(5856, "triangle"), "5856 triangles");
}

TEST(HostileJson, SnapshotNamesThatWouldOverwriteADiffImageAreRefused) {
    TempDir dir;
    writeText(dir / "s.json", R"({"format":"phong-session","version":1,"events":[
      {"op":"snapshot","name":"a"},{"op":"snapshot","name":"a.diff"}]})");
    EXPECT_NE(inputErrorOf([&] { loadSession(dir / "s.json"); })
                  .find("events[1].name: snapshot name \"a.diff\" would overwrite the difference image of snapshot \"a\""),
              std::string::npos);
    writeText(dir / "ok.json", R"({"format":"phong-session","version":1,"events":[{"op":"snapshot","name":"b.diff"}]})");
    EXPECT_NO_THROW(loadSession(dir / "ok.json"));
}

TEST(HostileJson, ACameraLookingAlongItsUpGetsASafeUpWithAWarning) {
    const JsonContext context{"c.json", {}, nullptr};
    Diagnostics d;
    const JsonContext warned{"c.json", {}, &d};
    const Json camera = Json::parse(R"({"eye":[0,5,0],"target":[0,0,0],"up":[0,1,0]})");
    const Camera c = cameraFromJson(camera, Place(warned, "scene.camera"));
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("scene.camera.up: is parallel to the view direction"), std::string::npos) << d.warnings[0];
    EXPECT_GT(glm::length(glm::cross(glm::normalize(c.target - c.eye), c.up)), 0.5f);
    const glm::mat4 view = c.view();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(view[i][j]));
    // A nearly-vertical view that lookAt handles is kept as written.
    const Json steep = Json::parse(R"({"eye":[0,5,0.01],"target":[0,0,0],"up":[0,1,0]})");
    EXPECT_EQ(cameraFromJson(steep, Place(context, "camera")).up, glm::vec3(0, 1, 0));
}

TEST(HostileObj, CoordinatesMustBeFiniteAs32BitFloats) {
    const std::string error = inputErrorOf([] { parseObj("v 0 1e39 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "big.obj"); });
    EXPECT_EQ(error, "big.obj:1: \"1e39\" in a vertex position is not a finite number");
    EXPECT_NO_THROW(parseObj("v 0 3e38 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "ok.obj"));
    EXPECT_NE(inputErrorOf([] { parseObj("v 0 0 0\nvn 0 -1e40 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "n.obj"); }).find("n.obj:2:"),
              std::string::npos);
}

TEST(HostileObj, IndicesBeyondAnIntAreOutOfRange) {
    // Found by the OBJ fuzz target: strtol saturates at LONG_MIN, whose negation overflowed.
    const std::string error = inputErrorOf([] { parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2777777777777777777777 -1\n", "i.obj"); });
    EXPECT_EQ(error, "i.obj:4: index \"-2777777777777777777...\" is out of range");
    EXPECT_NE(inputErrorOf([] { parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967299\n", "j.obj"); }).find("out of range"),
              std::string::npos);
}

} // namespace
} // namespace phong

// The phong-session format: round trips, replay on the core, and every kind of bad session.
#include "phong/core/document.h"
#include "phong/core/preset.h"
#include "phong/core/scene_json.h"
#include "phong/core/session.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

Scene replayed(const Session& session) {
    Document doc(session.scene);
    SessionPlayer player(std::make_shared<const Session>(session));
    player.rewind(doc);
    while (!player.done()) player.step(doc);
    return doc.scene();
}

std::string loadError(const std::filesystem::path& path) {
    try {
        loadSession(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

const char* kEveryEventKind = R"({
  "format": "phong-session", "version": 1,
  "scene": {"model": {"primitive": "sphere"}, "lights": [{"id": "key", "position": [2, 2, 2]}]},
  "events": [
    {"t": 0.5, "op": "set", "path": "material.kd", "value": 0.7},
    {"op": "add_light", "light": {"id": "rim", "position": [0, 3, -2], "ld": [0.5, 0.5, 0.5], "ls": [1, 1, 1], "enabled": true}},
    {"op": "set", "path": "lights.rim.enabled", "value": false},
    {"op": "remove_light", "id": "key"},
    {"op": "load_preset", "preset": {"name": "Inline", "Od": [0, 1, 0], "kd": 0.9}},
    {"op": "load_preset", "file": "gold.json"},
    {"op": "load_model", "model": {"obj": "tri.obj"}},
    {"op": "set", "path": "attenuation.mode", "value": "distance"},
    {"op": "set", "path": "attenuation.c2", "value": 0.5},
    {"op": "set", "path": "shading", "value": "blinn-phong"},
    {"op": "undo"},
    {"op": "redo"},
    {"op": "snapshot", "name": "end"}
  ]
})";

void writeEveryEventSession(const TempDir& dir) {
    savePreset(dir / "gold.json", builtinMaterials()[4]);
    writeText(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeText(dir / "s.json", kEveryEventKind);
}

} // namespace

TEST(Session, EveryEventKindReplaysToTheSameSceneAsDirectEdits) {
    TempDir dir;
    writeEveryEventSession(dir);
    Diagnostics d;
    const Session session = loadSession(dir / "s.json", &d);
    EXPECT_TRUE(d.warnings.empty());
    ASSERT_EQ(session.events.size(), 13u);
    EXPECT_DOUBLE_EQ(session.events[0].t, 0.5);

    Scene direct = session.scene;
    direct.material().kd = 0.7f;
    direct.lights.push_back(Light{"rim", {0, 3, -2}, {0.5f, 0.5f, 0.5f}, {1, 1, 1}, false});
    direct.lights.erase(direct.lights.begin());
    direct.material() = builtinMaterials()[4];
    direct.model.filePath = (dir / "tri.obj").lexically_normal().string();
    direct.model.creaseDeg = kLegacyCreaseDeg; // the file gives no crease_deg: smooth everywhere, as before
    direct.model.useMtl = false;               // version 1: one material for the whole model
    direct.attenuation.mode = AttenuationMode::Distance;
    direct.attenuation.c2 = 0.5f;
    direct.shading = ShadingModel::BlinnPhong;
    EXPECT_EQ(replayed(session), direct);
}

TEST(Session, SaveThenLoadGivesTheSameSessionWithRelativePaths) {
    TempDir dir;
    writeEveryEventSession(dir);
    const Session session = loadSession(dir / "s.json");
    saveSession(dir / "copy.json", session);
    const Json saved = readJsonFile(dir / "copy.json");
    EXPECT_EQ(saved["events"][6]["model"]["obj"], "tri.obj"); // relative to the session's folder
    const Session again = loadSession(dir / "copy.json");
    EXPECT_EQ(again.scene, session.scene);
    EXPECT_EQ(sessionToJson(again, dir.path()), sessionToJson(session, dir.path()));
    EXPECT_EQ(replayed(again), replayed(session));
}

TEST(Session, MissingKeysTakeTheDocumentedDefaults) {
    TempDir dir;
    writeText(dir / "s.json", R"({"format":"phong-session","version":1})");
    const Session s = loadSession(dir / "s.json");
    EXPECT_EQ(s.scene, defaultScene());
    EXPECT_TRUE(s.events.empty());
}

TEST(Session, UnknownKeysAreWarnedAboutAndOutOfRangeValuesClamped) {
    TempDir dir;
    writeText(dir / "s.json", R"({"format":"phong-session","version":1,"extra":1,
      "scene":{"material":{"kd":1.3},"sparkle":true},
      "events":[{"op":"set","path":"material.ks","value":7}]})");
    Diagnostics d;
    const Session s = loadSession(dir / "s.json", &d);
    EXPECT_EQ(s.scene.material().kd, 1.0f);
    EXPECT_EQ(replayed(s).material().ks, 1.0f);
    ASSERT_EQ(d.warnings.size(), 4u) << d.warnings[0];
    const std::string all = d.warnings[0] + d.warnings[1] + d.warnings[2] + d.warnings[3];
    for (const char* expected : {"extra: unknown key", "scene.sparkle: unknown key", "scene.material.kd: 1.3 is outside",
                                 "events[0].value: 7 is outside"})
        EXPECT_NE(all.find(expected), std::string::npos) << expected << " in " << all;
}

TEST(Session, BadSessionsNameTheFileThePlaceAndTheProblem) {
    TempDir dir;
    writeText(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto check = [&](const std::string& events, const std::string& expected, const std::string& scene = "{}") {
        writeText(dir / "bad.json", R"({"format":"phong-session","version":1,"scene":)" + scene + R"(,"events":)" + events + "}");
        const std::string error = loadError(dir / "bad.json");
        EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
        EXPECT_NE(error.find(expected), std::string::npos) << "expected '" << expected << "' in: " << error;
    };
    check(R"([{"op":"explode"}])", "events[0].op: unknown op \"explode\"");
    check(R"([{"path":"material.kd"}])", "events[0]: missing \"op\"");
    check(R"([{"op":"set","path":"material.kd","value":"x"}])", "events[0].value: expected a number");
    check(R"([{"op":"set","path":"material.Od","value":[1,1]}])", "expected 3 numbers");
    check(R"([{"op":"set","path":"material.kd"}])", "\"set\" needs \"value\"");
    check(R"([{"op":"snapshot","name":"a"},{"op":"remove_light","id":"ghost"}])", "events[1]: no light with id \"ghost\"");
    check(R"([{"op":"set","path":"lights.ghost.enabled","value":true}])", "no light with id \"ghost\"");
    check(R"([{"op":"load_model","model":{"obj":"missing.obj"}}])", "missing.obj is missing");
    check(R"([{"op":"load_preset","file":"nope.json"}])", "nope.json: no such file");
    check(R"([{"op":"snapshot","name":"../../x"}])", "not a safe snapshot name");
    check(R"([{"op":"snapshot","name":"a"},{"op":"snapshot","name":"a"}])", "used twice");
    check(R"([{"op":"undo"}])", "events[0]: undo with nothing to undo");
    check(R"([{"op":"set","path":"material.kd","value":0.5},{"op":"redo"}])", "events[1]: redo with nothing to redo");
    check(R"({"op":"undo"})", "events: expected an array");
    check(R"([{"op":"add_light","light":{"id":"key"}}])", "a light with id \"key\" already exists");
    check("[]", "scene.lights[0].position: expected 3 numbers", R"({"lights":[{"id":"a","position":[1,2]}]})");
    check("[]", "scene.model: OBJ file", R"({"model":{"obj":"gone.obj"}})");
    check("[]", "scene.shading: \"toon\" is not one of", R"({"shading":"toon"})");
    check("[]", "scene.lights[1].id: duplicate light id", R"({"lights":[{"id":"a"},{"id":"a"}]})");

    writeText(dir / "bad.json", R"({"format":"phong-session","version":1,"events":[)");
    EXPECT_NE(loadError(dir / "bad.json").find("not valid JSON"), std::string::npos);
    EXPECT_NE(loadError(dir / "absent.json").find("absent.json: no such file"), std::string::npos);
}

TEST(Session, APlayerStepsAndSeeks) {
    TempDir dir;
    writeEveryEventSession(dir);
    auto session = std::make_shared<const Session>(loadSession(dir / "s.json"));
    Document doc;
    SessionPlayer player(session);
    player.seek(doc, 1);
    EXPECT_FLOAT_EQ(doc.scene().material().kd, 0.7f);
    EXPECT_EQ(player.position(), 1u);
    player.seek(doc, 0);
    EXPECT_EQ(doc.scene(), session->scene);
    player.seek(doc, session->events.size());
    EXPECT_TRUE(player.done());
    EXPECT_EQ(doc.scene(), replayed(*session));
}

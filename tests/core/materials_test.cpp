// Parts and materials by id: how an OBJ becomes parts, the materials a model brings, the property
// paths over id-keyed collections (one schema for every field), the material commands, version-2
// sessions and the MTL round trip. Version-1 meaning is checked in session_test and the goldens.
#include "support/input_error.h"
#include "support/test_paths.h"

#include "phong/core/command.h"
#include "phong/core/document.h"
#include "phong/core/field_schema.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"
#include "phong/core/preset.h"
#include "phong/core/property_path.h"
#include "phong/core/scene_json.h"
#include "phong/core/session.h"

#include <gtest/gtest.h>

using namespace phong;
using phong::test::fixtures;
using phong::test::inputErrorOf;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

const std::filesystem::path kThree = fixtures() / "obj" / "three_materials.obj";

ModelSource objModel(const std::filesystem::path& path) { return ModelSource{Primitive::Sphere, path.string()}; }

// The scene the editor has after opening the three-materials fixture.
Scene threeMaterialScene() {
    Scene scene = defaultScene();
    LoadModelCommand(objModel(kThree), modelMaterials(objModel(kThree))).apply(scene);
    return scene;
}

const JsonContext kContext{"", {}, nullptr};
const Place kPlace(kContext, "test");

Session sessionFrom(const std::string& text, const TempDir& dir, Diagnostics* d = nullptr) {
    writeText(dir / "s.json", text);
    return loadSession(dir / "s.json", d);
}

Scene replayed(const Session& session) {
    Document doc(session.scene, [] { return 0.0; });
    SessionPlayer player(std::make_shared<const Session>(session));
    player.rewind(doc);
    while (!player.done()) player.step(doc);
    return doc.scene();
}

} // namespace

// --- parts ---

TEST(Parts, AnObjBecomesOnePartPerObjectAndMaterialInFileOrder) {
    const ObjModel m = loadObj(kThree);
    ASSERT_EQ(m.mesh.parts.size(), 4u);
    const std::vector<std::pair<std::string, std::string>> expected = {
        {"Left", "red_paint"}, {"Middle", "green_paint"}, {"Right", "blue_paint"}, {"Floor", "concrete"}};
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const MeshPart& p = m.mesh.parts[i];
        EXPECT_EQ(p.name, expected[i].first);
        EXPECT_EQ(p.material, expected[i].second);
        EXPECT_EQ(p.firstIndex, next) << p.name; // the ranges cover the indices in order
        next += p.indexCount;
    }
    EXPECT_EQ(next, m.mesh.indices.size());
    // Middle's faces come in two runs in the file; its part holds all six quads.
    EXPECT_EQ(m.mesh.parts[1].indexCount, 6u * 2u * 3u);
}

TEST(Parts, AnObjectWithSeveralMaterialsNamesEachPartByBoth) {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                             "o Cone\nusemtl Green\nf 1 2 3\nusemtl Red\nf 2 4 3\n"
                             "f 1 3 2\n"; // back to no group change: still Cone (Red)
    const ObjModel m = parseObj(text, "cone.obj");
    ASSERT_EQ(m.mesh.parts.size(), 2u);
    EXPECT_EQ(m.mesh.parts[0].name, "Cone (Green)");
    EXPECT_EQ(m.mesh.parts[1].name, "Cone (Red)");
    EXPECT_EQ(m.mesh.parts[1].indexCount, 6u);
    // Faces outside any object are named after the file; a primitive is one part.
    EXPECT_EQ(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "dir/bunny.obj").mesh.parts.at(0).name, "bunny");
    EXPECT_EQ(makePrimitive(Primitive::Torus).parts.at(0).name, "torus");
}

// --- the materials a model brings ---

TEST(ModelMaterials, TheMtlByNameAndADefaultForANameNoMtlDefinesWithAWarning) {
    Diagnostics d;
    const MaterialMap materials = modelMaterials(objModel(kThree), &d);
    ASSERT_EQ(materials.size(), 4u);
    EXPECT_NEAR(materials.at("red_paint").kd, 0.8f, 1e-6f);
    EXPECT_NEAR(materials.at("blue_paint").n, 200.0f, 1e-4f);
    // The default material, split as an MTL file's K would be: the same shading.
    const Material m;
    EXPECT_EQ(materials.at("concrete"), materialFromReflectances("concrete", m.ka * m.Oa, m.kd * m.Od, m.ks * m.Os, m.n));
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("three_materials.obj: \"usemtl concrete\" names no material"), std::string::npos)
        << d.warnings[0];
    EXPECT_TRUE(modelMaterials(ModelSource{}).empty()); // a primitive brings none
}

TEST(ModelMaterials, LoadingAModelAddsThemAndEachPartIsDrawnWithItsOwn) {
    const Scene scene = threeMaterialScene();
    EXPECT_EQ(scene.materials.size(), 5u); // default stays, unused
    const ObjModel m = loadObj(kThree);
    EXPECT_EQ(scene.materialIdForPart("Left", "red_paint"), "red_paint");
    EXPECT_EQ(scene.materialIdForPart("Floor", "concrete"), "concrete");
    // A version-1 model (useMtl false) draws every part with the default material.
    Scene one = scene;
    one.model.useMtl = false;
    EXPECT_EQ(one.materialIdForPart("Left", "red_paint"), "default");
    // An assignment wins; one to a material the scene lacks falls back.
    Scene assigned = scene;
    assigned.assign["Left"] = "blue_paint";
    EXPECT_EQ(assigned.materialIdForPart("Left", "red_paint"), "blue_paint");
    assigned.assign["Left"] = "gone";
    EXPECT_EQ(assigned.materialIdForPart("Left", "red_paint"), "red_paint");
}

// --- property paths ---

TEST(MaterialPaths, AnEditByIdChangesThatMaterialOnlyAndUndoes) {
    Document doc(threeMaterialScene());
    const Scene before = doc.scene();
    doc.execute(std::make_unique<SetPropertyCommand>(materialPath("green_paint", "kd"), 0.25));
    EXPECT_FLOAT_EQ(doc.scene().material("green_paint").kd, 0.25f);
    for (const auto& [id, m] : before.materials) {
        if (id != "green_paint") {
            EXPECT_EQ(doc.scene().material(id), m) << id;
        }
    }
    doc.undo();
    EXPECT_EQ(doc.scene(), before);
    // The whole material, read over its current values.
    doc.execute(std::make_unique<SetPropertyCommand>(materialPath("red_paint"), Json{{"ks", 0.0}}));
    EXPECT_EQ(doc.scene().material("red_paint").ks, 0.0f);
    EXPECT_EQ(doc.scene().material("red_paint").kd, before.material("red_paint").kd);
}

// Version 1 and 2 files wrote ids with dots bare; they keep their meaning.
TEST(MaterialPaths, IdsWithDotsAndSpacesResolveAgainstTheSceneInVersionTwoFiles) {
    const JsonContext v2Context{"", {}, nullptr, 2};
    const Place v2(v2Context, "test");
    Scene scene = defaultScene();
    scene.materials.emplace("Material.001", Material{});
    scene.materials.emplace("Cone (Green)", Material{});
    setProperty(scene, "materials.Material.001.kd", 0.5, v2);
    setProperty(scene, "materials.Cone (Green).n", 7, v2);
    EXPECT_EQ(scene.material("Material.001").kd, 0.5f);
    EXPECT_EQ(scene.material("Cone (Green)").n, 7.0f);
    EXPECT_EQ(getProperty(scene, "materials.Material.001", v2)["kd"], 0.5);
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, "materials.Material.002.kd", 0.5, v2); }),
              "test: no material with id \"Material.002\"");
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, "materials.Material.001.gloss", 0.5, v2); }),
              "test: unknown property \"materials.Material.001.gloss\"");
}

// From version 3 a path addresses one thing whatever ids the scene holds: bare ids end at the
// first dot, others are bracketed, and the editor's paths bracket what needs it.
TEST(MaterialPaths, APathAddressesOneMaterialWhateverIdsTheSceneHolds) {
    Scene scene = defaultScene();
    scene.materials.emplace("a", Material{});
    scene.materials.emplace("a.kd", Material{});
    scene.materials.emplace("Material.001", Material{});
    scene.materials.emplace("Cone (Green)", Material{});
    setProperty(scene, materialPath("a", "kd"), 0.25, kPlace);
    EXPECT_EQ(scene.material("a").kd, 0.25f);
    EXPECT_EQ(scene.material("a.kd"), Material{});
    setProperty(scene, materialPath("a.kd", "kd"), 0.75, kPlace);
    EXPECT_EQ(scene.material("a.kd").kd, 0.75f);
    EXPECT_EQ(scene.material("a").kd, 0.25f);
    EXPECT_EQ(materialPath("a.kd", "kd"), "materials[\"a.kd\"].kd");
    EXPECT_EQ(materialPath("Cone (Green)", "n"), "materials.Cone (Green).n");
    setProperty(scene, "materials[\"Material.001\"]", Json{{"n", 9}}, kPlace);
    EXPECT_EQ(scene.material("Material.001").n, 9.0f);
    EXPECT_EQ(getProperty(scene, "materials[\"a.kd\"].kd", kPlace), 0.75);
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, "materials.Material.001.kd", 0.5, kPlace); }),
              "test: no material with id \"Material\" (an id with dots is written in brackets: materials[\"Material.001\"])");
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, "materials[\"a.kd\"]kd", 0.5, kPlace); }),
              "test: \"materials[\"a.kd\"]kd\": a bracketed id is followed by '.' or nothing");
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, "materials[a.kd].kd", 0.5, kPlace); }).substr(0, 40),
              std::string("test: \"materials[a.kd].kd\": a bracketed id").substr(0, 40));
    // A part name with dots, bracketed the same way.
    scene.assign.clear();
    setProperty(scene, assignPath("tall.block"), "a.kd", kPlace);
    EXPECT_EQ(scene.assign.at("tall.block"), "a.kd");
    EXPECT_EQ(assignPath("tall.block"), "model.assign[\"tall.block\"]");
}

TEST(MaterialPaths, ThePrimitiveAndTheObjOfAModelCanEachBeSet) {
    Scene scene = defaultScene();
    setProperty(scene, "model.primitive", "torus", kPlace);
    EXPECT_EQ(scene.model.primitive, Primitive::Torus);
    checkPropertyValue("model.primitive", "cube", kPlace);
    setProperty(scene, "model.obj", "/models/box.obj", kPlace);
    EXPECT_EQ(scene.model.filePath, "/models/box.obj");
    EXPECT_EQ(scene.model.creaseDeg, kDefaultCreaseDeg);
    EXPECT_EQ(getProperty(scene, "model.primitive", kPlace), nullptr);
    setProperty(scene, "model.primitive", "sphere", kPlace);
    EXPECT_FALSE(scene.model.isFile());
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, "model.crease_deg", 30, kPlace); }),
              "test: \"model.crease_deg\": only an OBJ model has \"crease_deg\"");
}

// One camera field is checked against the camera of the scene at that event, not the default one.
TEST(MaterialPaths, ACameraFieldIsCheckedAgainstTheScenesCameraAtThatEvent) {
    Json root = Json::parse(R"({"format": "phong-session", "version": 3, "events": [
        {"op": "set", "path": "camera.far", "value": 500},
        {"op": "set", "path": "camera.near", "value": 120},
        {"op": "set", "path": "camera.eye", "value": [0, 0, 10]},
        {"op": "set", "path": "camera.target", "value": [0, 0, 4]}]})");
    const JsonContext context{"s.json", {}, nullptr};
    Session session;
    EXPECT_EQ(inputErrorOf([&] { session = sessionFromJson(root, context); checkSession(session, "s.json"); }), "(no error)");
    // Still refused where the scene at that event makes it wrong.
    root["events"][0]["value"] = 50;
    EXPECT_NE(inputErrorOf([&] { session = sessionFromJson(root, context); checkSession(session, "s.json"); }).find("near"),
              std::string::npos);
}

TEST(MaterialPaths, IdsWithDotsAndSpacesNeedNoBracketsWhereTheyCannotBeMistaken) {
    Scene scene = defaultScene();
    scene.materials.emplace("Cone (Green)", Material{});
    setProperty(scene, "materials.Cone (Green).n", 7, kPlace);
    EXPECT_EQ(scene.material("Cone (Green)").n, 7.0f);
    // Version 2 has no "material" section: the default material is addressed by id.
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, "material.kd", 0.5, kPlace); }),
              "test: unknown property \"material.kd\"");
}

TEST(MaterialPaths, APartIsReassignedAndTheAssignmentRemovedWithNull) {
    Scene scene = threeMaterialScene();
    setProperty(scene, assignPath("Left"), "green_paint", kPlace);
    EXPECT_EQ(scene.materialIdForPart("Left", "red_paint"), "green_paint");
    EXPECT_EQ(getProperty(scene, assignPath("Left"), kPlace), "green_paint");
    EXPECT_EQ(inputErrorOf([&] { setProperty(scene, assignPath("Left"), "nope", kPlace); }),
              "test: no material with id \"nope\"");
    SetPropertyCommand back(assignPath("Right"), "red_paint");
    back.apply(scene);
    back.undo(scene); // Right had no assignment: undo removes it again
    EXPECT_FALSE(scene.assign.count("Right"));
    setProperty(scene, assignPath("Left"), nullptr, kPlace);
    EXPECT_TRUE(scene.assign.empty());
}

TEST(FieldSchema, EveryFieldOfTheTableResolvesAndTheReadersClampToItsRange) {
    Scene scene = defaultScene();
    const std::map<std::string_view, std::string> prefix = {{"scene", ""},
                                                            {"materials.<id>", "materials.default."},
                                                            {"lights[]", "lights.key."},
                                                            {"attenuation", "attenuation."},
                                                            {"transform", "transform."},
                                                            {"camera", "camera."},
                                                            {"environment", "environment."}};
    int checked = 0;
    for (const FieldSection& section : allFieldSections()) {
        for (std::size_t i = 0; i < section.specs.size(); ++i) {
            const FieldSpec& spec = section.specs[i];
            const std::string path = prefix.at(section.name) + std::string(spec.key);
            const Json current = getProperty(scene, path, kPlace);
            setProperty(scene, path, current, kPlace); // its own value is accepted as it is
            EXPECT_EQ(getProperty(scene, path, kPlace), current) << path;
            if (spec.kind == FieldKind::Number && spec.bounded()) {
                Diagnostics d;
                const JsonContext warned{"test", {}, &d};
                Scene scratch = scene;
                setProperty(scratch, path, static_cast<double>(spec.max) * 2.0 + 1.0, Place(warned, path));
                EXPECT_EQ(getProperty(scratch, path, kPlace).get<float>(), spec.max) << path;
                EXPECT_EQ(d.warnings.size(), 1u) << path;
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 13 + 11 + 15 + 5 + 3 + 6 + 9 + 5); // a material has 13 values (its measured BRDF, Ke, unlit and alphaCutoff among them) and 11 maps; the scene 9 of its own (the shadow catcher last); the environment 5
}

TEST(FieldSchema, TheDocsListEveryFieldWithItsRangeAndDefault) {
    const std::string docs = phong::test::readText(std::filesystem::path(PHONG_TEST_FIXTURES_DIR) / ".." / ".." / "docs" /
                                                   "file-formats.md");
    std::string missing;
    for (const FieldSection& section : allFieldSections()) {
        for (std::size_t i = 0; i < section.specs.size(); ++i) {
            const std::string row = fieldDocsRow(section.name, section.specs[i], section.defaults[i]);
            if (docs.find(row) == std::string::npos) missing += row + "\n";
        }
    }
    EXPECT_EQ(missing, "") << "docs/file-formats.md lacks these rows of the field table (or has them otherwise):\n"
                           << missing;
}

// --- material commands ---

TEST(MaterialCommands, AddRemoveAndDeleteWithAReplacementUndoExactly) {
    const ObjModel m = loadObj(kThree);
    Document doc(threeMaterialScene());
    const Scene original = doc.scene();
    doc.execute(std::make_unique<AddMaterialCommand>("gold", builtinMaterials()[4]));
    EXPECT_EQ(doc.scene().material("gold"), builtinMaterials()[4]);
    EXPECT_NE(inputErrorOf([&] { doc.execute(std::make_unique<AddMaterialCommand>("gold", Material{})); }).find("already exists"),
              std::string::npos);
    doc.execute(std::make_unique<SetPropertyCommand>(assignPath("Floor"), "red_paint"));
    // Deleting red_paint: Left (by its MTL name) and Floor (by assignment) both get gold.
    doc.execute(makeDeleteMaterial(doc.scene(), m.mesh.parts, "red_paint", "gold"));
    EXPECT_FALSE(doc.scene().findMaterial("red_paint"));
    EXPECT_EQ(doc.scene().materialIdForPart("Left", "red_paint"), "gold");
    EXPECT_EQ(doc.scene().materialIdForPart("Floor", "concrete"), "gold");
    EXPECT_EQ(doc.history().at(doc.history().cursor() - 1).label(), "Delete material red_paint");
    doc.undo();
    doc.undo();
    doc.undo();
    EXPECT_EQ(doc.scene(), original);
    // The last material cannot go; nor can one replace itself.
    Document one;
    EXPECT_NE(inputErrorOf([&] { one.execute(std::make_unique<RemoveMaterialCommand>("default", "default")); }), "(no error)");
}

TEST(MaterialCommands, EveryCommandReadsBackFromItsEventAndReplaysTheSame) {
    const ObjModel m = loadObj(kThree);
    const Scene start = threeMaterialScene();
    std::vector<std::unique_ptr<Command>> commands;
    Material fresh;
    fresh.name = "New";
    commands.push_back(std::make_unique<AddMaterialCommand>("new one", fresh));
    commands.push_back(std::make_unique<LoadPresetCommand>("green_paint", builtinMaterials()[2]));
    commands.push_back(std::make_unique<SetPropertyCommand>(assignPath("Right"), "new one"));
    commands.push_back(makeDeleteMaterial(start, m.mesh.parts, "concrete", "default"));
    Scene direct = start, throughJson = start;
    for (const auto& c : commands) {
        c->apply(direct);
        const Json event = c->toJson({});
        commandFromJson(event, Place(kContext, "event"))->apply(throughJson);
        EXPECT_EQ(throughJson, direct) << event.dump();
    }
}

TEST(MaterialCommands, AGroupIsAllOrNothing) {
    Scene scene = defaultScene();
    const Scene before = scene;
    std::vector<std::unique_ptr<Command>> edits;
    edits.push_back(std::make_unique<SetPropertyCommand>("materials.default.kd", 0.1));
    edits.push_back(std::make_unique<RemoveLightCommand>("no such light"));
    CompositeCommand group("Two edits", std::move(edits));
    EXPECT_NE(inputErrorOf([&] { group.apply(scene); }), "(no error)");
    EXPECT_EQ(scene, before);
}

// --- sessions, version 2 ---

TEST(SessionV2, TheSceneOverridesTheMtlByIdAssignsPartsAndLoadsPresetsIntoOneMaterial) {
    TempDir dir;
    const std::string obj = kThree.string();
    const Session s = sessionFrom(R"({"format":"phong-session","version":2,
      "scene":{"model":{"obj":")" + obj + R"(","assign":{"Floor":"blue_paint"}},
               "materials":{"red_paint":{"kd":0.5},"extra":{"Od":[0,1,0]}}},
      "events":[{"op":"load_preset","material":"green_paint","preset":{"name":"Gold","kd":0.9}},
                {"op":"set","path":"materials.extra.ks","value":0.0}]})",
                                  dir);
    const Scene& scene = s.scene;
    EXPECT_EQ(scene.material("red_paint").kd, 0.5f);                       // the file's value over the MTL's
    EXPECT_NEAR(scene.material("red_paint").ks, 0.5f, 1e-6f);             // the MTL's where the file is silent
    EXPECT_NEAR(scene.material("blue_paint").n, 200.0f, 1e-4f);           // the MTL's own
    EXPECT_EQ(scene.material("extra").Od, glm::vec3(0, 1, 0));            // the file's own
    EXPECT_FALSE(scene.findMaterial("default"));                           // "materials" given: exactly those (and the MTL's)
    EXPECT_EQ(scene.materialIdForPart("Floor", "concrete"), "blue_paint");
    const Scene end = replayed(s);
    EXPECT_EQ(end.material("green_paint").name, "Gold");
    EXPECT_EQ(end.material("red_paint"), scene.material("red_paint"));   // only the named material changed
    EXPECT_EQ(end.material("extra").ks, 0.0f);
}

TEST(SessionV2, LoadPresetNeedsTheMaterialAndVersionOneKeepsItsMeaning) {
    TempDir dir;
    EXPECT_NE(inputErrorOf([&] {
                  sessionFrom(R"({"format":"phong-session","version":2,"events":[{"op":"load_preset","preset":{"kd":1}}]})", dir);
              }).find("events[0]: load_preset needs \"material\""),
              std::string::npos);
    // Version 1: the one material, the MTL ignored, material.<field> paths.
    const std::string obj = kThree.string();
    const Session one = sessionFrom(R"({"format":"phong-session","version":1,
      "scene":{"model":{"obj":")" + obj + R"("},"material":{"kd":0.3}},
      "events":[{"op":"set","path":"material.ks","value":0.9},{"op":"load_preset","preset":{"name":"P","n":5}},
                {"op":"load_model","model":{"obj":")" + obj + R"("}}]})",
                                    dir);
    EXPECT_EQ(one.scene.materials.size(), 1u);
    EXPECT_FALSE(one.scene.model.useMtl);
    const Scene end = replayed(one);
    EXPECT_EQ(end.materials.size(), 1u); // load_model in version 1 brings no materials
    EXPECT_EQ(end.material().name, "P");
    EXPECT_EQ(end.materialIdForPart("Left", "red_paint"), "default");
}

TEST(SessionV2, TheEditorsSaveReadsBackToTheSameScene) {
    TempDir dir;
    Scene scene = threeMaterialScene();
    scene.assign["Middle"] = "red_paint";
    scene.material("blue_paint").kd = 0.123f;
    saveSession(dir / "saved.json", Session{scene, {}});
    const Session back = loadSession(dir / "saved.json");
    EXPECT_EQ(back.scene, scene);
    EXPECT_EQ(readJsonFile(dir / "saved.json")["version"], kSessionVersion);
}

// --- MTL ---

TEST(MtlRoundTrip, ImportExportImportGivesTheSameMaterials) {
    TempDir dir;
    const MaterialMap imported = modelMaterials(objModel(kThree));
    writeText(dir / "out.mtl", materialsToMtl(imported));
    const std::vector<Material> again = loadMtl(dir / "out.mtl");
    ASSERT_EQ(again.size(), imported.size());
    for (const Material& m : again) {
        ASSERT_TRUE(imported.count(m.name)) << m.name;
        EXPECT_EQ(m, imported.at(m.name)) << m.name;
    }
}

TEST(SessionV2, EveryMaterialEditIsRecordedAndTheSavedRecordingReplaysToTheLiveScene) {
    TempDir dir;
    const ObjModel m = loadObj(kThree);
    Document doc(defaultScene(), [] { return 0.0; });
    doc.startRecording();
    doc.execute(std::make_unique<LoadModelCommand>(objModel(kThree), modelMaterials(objModel(kThree))));
    doc.execute(std::make_unique<SetPropertyCommand>(materialPath("blue_paint", "Od"), Json::array({0.5, 0.5, 0})));
    doc.execute(std::make_unique<SetPropertyCommand>(assignPath("Middle"), "blue_paint"));
    doc.execute(std::make_unique<AddMaterialCommand>("chalk", Material{}));
    doc.execute(std::make_unique<LoadPresetCommand>("chalk", builtinMaterials()[1]));
    doc.execute(makeDeleteMaterial(doc.scene(), m.mesh.parts, "red_paint", "chalk"));
    doc.undo();
    doc.redo();
    doc.stopRecording();
    saveSession(dir / "recorded.json", doc.recording());
    const Session back = loadSession(dir / "recorded.json");
    EXPECT_EQ(back.events.size(), 8u);
    EXPECT_EQ(replayed(back), doc.scene());
}

TEST(HistoryLabels, SayWhatChangedAsAPersonReadsIt) {
    const auto label = [](const std::string& path, const Json& value) { return SetPropertyCommand(path, value).label(); };
    EXPECT_EQ(label("materials.green_paint.kd", 0.42500001192092896), "kd 0.425 (green_paint)");
    EXPECT_EQ(label("materials.Material.001.Od", Json::array({0.1, 0.2, 0.30000001192092896})), "Od [0.1, 0.2, 0.3] (Material.001)");
    EXPECT_EQ(label(materialPath("a.b", "ks"), 0.5), "ks 0.5 (a.b)");
    EXPECT_EQ(label(materialPath("tallBox", "name"), "Glossy teal"), "Rename material tallBox to Glossy teal");
    EXPECT_EQ(label("materials.Material.001", Json{{"kd", 1}}), "Material Material.001");
    EXPECT_EQ(label("model.assign.Left", "blue_paint"), "Assign blue_paint to Left");
    EXPECT_EQ(label("model.assign.Left", nullptr), "Unassign Left");
    EXPECT_EQ(label("lights.key.position", Json::array({1, 2, 3})), "key position [1, 2, 3]");
    EXPECT_EQ(label("lights.key.enabled", false), "key enabled off");
    EXPECT_EQ(label("shading", "gouraud"), "shading gouraud");
    EXPECT_EQ(label("camera", toJson(Camera{})), "camera");
}

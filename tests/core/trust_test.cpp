// What a user's files must never do to their work (issue 19): a file's material ids that collide
// with the editor's or with each other, numbers beyond float range that once wrote files nothing
// could read back, MTL files with more materials than a scene holds, line endings and indices
// at the edges, and the saves that must touch nothing but their own temporaries.
#include "phong/core/command.h"
#include "phong/core/json_place.h"
#include "phong/core/mesh.h"
#include "phong/core/mtl.h"
#include "phong/core/preset.h"
#include "phong/core/session.h"
#include "support/input_error.h"
#include "support/test_paths.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using namespace phong;
using phong::test::inputErrorOf;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

std::string joined(const Diagnostics& d) {
    std::string all;
    for (const std::string& w : d.warnings) all += w + "\n";
    return all;
}

// --- Material ids: the file's never collide with the editor's or with each other ---

TEST(Trust, AFilesDefaultMaterialWinsWhenAModelIsOpenedFresh) {
    TempDir dir;
    writeText(dir / "teapot.mtl", "newmtl default\nKd 1 1 1\nKa 0 0 0\nKs 0 0 0\n");
    writeText(dir / "teapot.obj", "mtllib teapot.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl default\nf 1 2 3\n");
    const ModelSource model{Primitive::Sphere, (dir / "teapot.obj").string()};
    Scene scene = starterScene();
    scene.transform.scale = 3.0f;
    scene.materials.emplace("left over", Material{});
    LoadModelCommand load(model, modelMaterials(model), ModelMaterials::Fresh);
    load.apply(scene);
    EXPECT_EQ(scene.material("default").Od, glm::vec3(1.0f)); // white, as the file says; not the editor's red
    EXPECT_EQ(scene.material("default").kd, 1.0f);
    EXPECT_EQ(scene.materials.size(), 1u);     // the earlier model's materials are gone
    EXPECT_EQ(scene.transform, Transform{}); // and its transform
    load.undo(scene);
    EXPECT_EQ(scene.transform.scale, 3.0f);
    EXPECT_TRUE(scene.findMaterial("left over"));
    EXPECT_EQ(scene.material("default"), starterScene().material("default"));
}

TEST(Trust, ALoadModelEventWithoutFreshKeepsItsVersionTwoMeaning) {
    TempDir dir;
    writeText(dir / "m.mtl", "newmtl default\nKd 1 1 1\n");
    writeText(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl default\nf 1 2 3\n");
    for (const bool fresh : {false, true}) {
        Json event{{"op", "load_model"}, {"model", {{"obj", (dir / "m.obj").string()}}}};
        if (fresh) event["fresh"] = true;
        const JsonContext context{"s.json", dir.path(), nullptr, 2};
        std::unique_ptr<Command> command = commandFromJson(event, Place(context, "events[0]"));
        Scene scene = defaultScene();
        command->apply(scene);
        // Join (the old meaning): the scene's own default wins; Fresh: the file's.
        EXPECT_EQ(scene.material("default").Od, fresh ? glm::vec3(1.0f) : Material{}.Od) << fresh;
        EXPECT_EQ(command->toJson(dir.path()).contains("fresh"), fresh);
    }
}

TEST(Trust, MaterialNamesThatAreNotIdsGetIdsOfTheirOwn) {
    const std::string longA(200, 'a'), longB = std::string(200, 'a') + "b";
    EXPECT_NE(materialIdFromName(longA), materialIdFromName(longB));
    EXPECT_NE(materialIdFromName("\xff"), materialIdFromName("\\xff")); // raw byte against its printed form
    EXPECT_TRUE(isValidMaterialId(materialIdFromName(longA)));
    EXPECT_TRUE(isValidMaterialId(materialIdFromName("\xff")));
    EXPECT_EQ(materialIdFromName("plain"), "plain");

    TempDir dir;
    writeText(dir / "m.mtl", "newmtl " + longA + "\nKd 1 0 0\nnewmtl " + longB + "\nKd 0 0 1\n");
    writeText(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl " + longA + "\nf 1 2 3\nusemtl " +
                                 longB + "\nf 2 4 3\n");
    Diagnostics d;
    const ModelSource model{Primitive::Sphere, (dir / "m.obj").string()};
    const MaterialMap materials = modelMaterials(model, &d);
    ASSERT_EQ(materials.size(), 2u) << joined(d);
    EXPECT_EQ(joined(d).find("defined again"), std::string::npos);
    EXPECT_NE(joined(d).find("is not a valid id"), std::string::npos) << joined(d);
    Scene scene = defaultScene();
    LoadModelCommand(model, materials, ModelMaterials::Fresh).apply(scene);
    const ObjModel obj = loadObj(dir / "m.obj");
    ASSERT_EQ(obj.mesh.parts.size(), 2u);
    const Material& a = scene.material(scene.materialIdForPart(obj.mesh.parts[0].name, obj.mesh.parts[0].material));
    const Material& b = scene.material(scene.materialIdForPart(obj.mesh.parts[1].name, obj.mesh.parts[1].material));
    EXPECT_EQ(a.Od, glm::vec3(1, 0, 0));
    EXPECT_EQ(b.Od, glm::vec3(0, 0, 1)); // part B in its own colour, not A's
}

TEST(Trust, AnMtlWithMoreMaterialsThanASceneHoldsKeepsWhatFits) {
    TempDir dir;
    std::string mtl, obj = "mtllib many.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 300; ++i) {
        mtl += "newmtl m" + std::to_string(1000 + i) + "\nKd 0.5 0.5 0.5\n";
        obj += "usemtl m" + std::to_string(1000 + i) + "\nf 1 2 3\n";
    }
    writeText(dir / "many.mtl", mtl);
    writeText(dir / "many.obj", obj);
    Diagnostics d;
    const ModelSource model{Primitive::Sphere, (dir / "many.obj").string()};
    const MaterialMap materials = modelMaterials(model, &d);
    EXPECT_EQ(materials.size(), static_cast<std::size_t>(kMaxMaterials - 1));
    EXPECT_NE(joined(d).find("45 materials left out, from \"m1255\" on"), std::string::npos) << joined(d);
    for (const ModelMaterials policy : {ModelMaterials::Fresh, ModelMaterials::Join}) {
        Scene scene = defaultScene();
        EXPECT_EQ(inputErrorOf([&] { LoadModelCommand(model, materials, policy).apply(scene); }), "(no error)");
        EXPECT_EQ(scene.materials.size(), static_cast<std::size_t>(kMaxMaterials));
        EXPECT_TRUE(scene.findMaterial("default"));
    }
}

// --- Numbers: refused where they cannot mean anything, and never written ---

TEST(Trust, MtlNumbersBeyondFloatRangeAreRefusedWithTheFileLineAndMaterial) {
    for (const std::string value : {"1e39", "inf", "-inf", "nan", "NaN"}) {
        const std::string message = inputErrorOf([&] { parseMtl("newmtl red\nKa 0 0 0\nKd " + value + " 0.5 0.5\n", "m.mtl"); });
        EXPECT_EQ(message, "m.mtl:3: material \"red\": Kd value \"" + value + "\" is not a finite number") << value;
    }
    EXPECT_EQ(inputErrorOf([] { parseMtl("newmtl s\nNs 1e400\n", "m.mtl"); }), "m.mtl:2: material \"s\": Ns value \"1e400\" is not a finite number");
    // Finite values above 1 are still scaled into [0,1], as before.
    Diagnostics d;
    const std::vector<Material> ok = parseMtl("newmtl big\nKd 2 1 1\n", "m.mtl", &d);
    EXPECT_EQ(ok[0].kd, 1.0f);
    EXPECT_NE(joined(d).find("Kd above 1 scaled into [0,1]"), std::string::npos);
}

TEST(Trust, AModelWhoseMtlIsRefusedStillOpensWithAWarning) {
    TempDir dir;
    writeText(dir / "m.mtl", "newmtl red\nKd 1e39 0.5 0.5\n");
    writeText(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
    Diagnostics d;
    const MaterialMap materials = modelMaterials(ModelSource{Primitive::Sphere, (dir / "m.obj").string()}, &d);
    ASSERT_TRUE(materials.count("red"));
    EXPECT_TRUE(std::isfinite(materials.at("red").Od.r));
    EXPECT_NE(joined(d).find("m.mtl:2: material \"red\": Kd value \"1e39\" is not a finite number"), std::string::npos) << joined(d);
}

TEST(Trust, IllumIsReportedAsWritten) {
    Diagnostics d;
    parseMtl("newmtl x\nillum 99999999999\n", "m.mtl", &d);
    EXPECT_NE(joined(d).find("illum 99999999999 "), std::string::npos) << joined(d);
}

TEST(Trust, WritersRefuseNumbersThatCannotBeReadBack) {
    TempDir dir;
    Material bad;
    bad.Od.r = std::numeric_limits<float>::quiet_NaN();
    const std::string message = inputErrorOf([&] { savePreset(dir / "p.json", bad); });
    EXPECT_NE(message.find("p.json: refusing to write Od[0]: not a finite number"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(dir / "p.json"));
    Scene scene = defaultScene();
    scene.lights[0].position.y = std::numeric_limits<float>::infinity();
    EXPECT_NE(inputErrorOf([&] { saveSession(dir / "s.json", Session{scene, {}}); }).find("not a finite number"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "s.json"));
}

// --- Line ends and indices at the edges ---

TEST(Trust, ALoneCrEndsALineInObjAndMtl) {
    const ObjModel model = parseObj("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r", "mac.obj");
    EXPECT_EQ(model.mesh.triangleCount(), 1u);
    const ObjModel mixed = parseObj("v 0 0 0\r\nv 1 0 0\rv 0 1 0\nf 1 2 3", "mixed.obj");
    EXPECT_EQ(mixed.mesh.triangleCount(), 1u);
    EXPECT_EQ(inputErrorOf([] { parseObj("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 9\r", "mac.obj"); }).substr(0, 10), "mac.obj:4:");
    const std::vector<Material> m = parseMtl("newmtl a\rKd 0 1 0\rnewmtl b\rKd 0 0 1\r", "mac.mtl");
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[1].Od, glm::vec3(0, 0, 1));
}

TEST(Trust, TheMostNegativeIndexIsOutOfRangeNotUndefined) {
    const std::string message =
        inputErrorOf([] { parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n", "t.obj"); });
    EXPECT_NE(message.find("t.obj:4"), std::string::npos) << message;
}

TEST(Trust, ASelfCrossingPolygonOfMoreThan256VerticesIsWarnedAbout) {
    // A star polygon {301/150}: every edge crosses others.
    std::string text;
    const int n = 301;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979 * (150.0 * i) / n;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    text += "f";
    for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
    text += "\n";
    Diagnostics d;
    parseObj(text, "star.obj", &d);
    EXPECT_NE(joined(d).find("a polygon of 301 vertices crosses itself"), std::string::npos) << joined(d);
    // A simple polygon of as many vertices is not.
    std::string circle;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / n;
        circle += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    circle += "f";
    for (int i = 1; i <= n; ++i) circle += " " + std::to_string(i);
    Diagnostics none;
    parseObj(circle + "\n", "circle.obj", &none);
    EXPECT_EQ(joined(none), "");
}

} // namespace

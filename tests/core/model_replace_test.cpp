// Opening a model replaces what the previous model brought and keeps what the user made
// (ModelMaterials::Replace, issue 35): the McGuire teapot's textured "default" must not follow
// every later model, a glTF file's lamps must not light every later one, and File > New's one
// step back to the starter scene must take a map away too (sceneDifference).
#include "phong/core/command.h"
#include "phong/core/framing.h"
#include "phong/core/light_rig.h"
#include "phong/core/mesh.h"
#include "phong/core/obj_export.h"
#include "phong/core/preset.h"
#include "phong/core/scene_json.h"
#include "phong/core/session.h"
#include "support/test_paths.h"

#include <array>
#include <cmath>
#include <gtest/gtest.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

// A textured teapot in miniature: its MTL names the material "default" and gives it a map, as
// McGuire's teapot does; and a plain model with no MTL at all.
struct TwoModels {
    TempDir dir;
    ModelSource textured, plain;
    TwoModels() {
        writeText(dir / "default.mtl", "newmtl default\nKa 1 1 1\nKd 1 1 1\nKs 0.2 0.2 0.2\nmap_Kd default.png\n");
        writeText(dir / "teapot.obj", "mtllib default.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                      "usemtl default\nf 1/1 2/2 3/3\n");
        writeText(dir / "plain.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        textured = {Primitive::Sphere, (dir / "teapot.obj").string()};
        plain = {Primitive::Sphere, (dir / "plain.obj").string()};
    }
};

void open(Scene& scene, const ModelSource& model, std::vector<Light> lights = {},
          ModelMaterials policy = ModelMaterials::Replace) {
    LoadModelCommand(model, modelMaterials(model), policy, std::move(lights)).apply(scene);
}

Light lamp(std::string id) {
    Light light(std::move(id), {0.0f, 5.0f, 0.0f});
    light.kind = LightKind::Spot;
    return light;
}

} // namespace

TEST(ModelReplace, TheDefaultAModelBroughtGoesWithItAndTheUsersOwnStays) {
    TwoModels m;
    Scene scene = starterScene();
    open(scene, m.textured);
    ASSERT_TRUE(scene.material().maps[MapSlot::Diffuse]);
    EXPECT_TRUE(scene.material().fromModel);
    open(scene, m.plain);
    EXPECT_FALSE(scene.material().maps[MapSlot::Diffuse]) << "the teapot's map_Kd followed the next model";
    EXPECT_EQ(scene.material(), Material{});

    // The user's own default (edited on the sphere) is set up on purpose: it stays.
    Scene mine = starterScene();
    mine.material().kd = 0.33f;
    open(mine, m.plain);
    EXPECT_EQ(mine.material().kd, 0.33f);
    EXPECT_FALSE(mine.material().fromModel);
}

TEST(ModelReplace, TheUsersMaterialsStayBesideTheModelsAndThePreviousModelsGo) {
    TwoModels m;
    Scene scene = starterScene();
    scene.materials.emplace("my red", Material{});
    writeText(m.dir / "other.mtl", "newmtl brass\nKd 0.8 0.6 0.2\n");
    writeText(m.dir / "other.obj", "mtllib other.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl brass\nf 1 2 3\n");
    open(scene, {Primitive::Sphere, (m.dir / "other.obj").string()});
    EXPECT_TRUE(scene.findMaterial("my red"));
    ASSERT_TRUE(scene.findMaterial("brass"));
    EXPECT_TRUE(scene.material("brass").fromModel);
    open(scene, m.textured);
    EXPECT_TRUE(scene.findMaterial("my red"));
    EXPECT_FALSE(scene.findMaterial("brass")) << "the previous model's material stayed";
}

TEST(ModelReplace, LightsAModelBroughtGoWithItAndTheStartersComeBackWhenNoneOfTheUsersAreLeft) {
    TwoModels m;
    Scene scene = starterScene();
    open(scene, m.textured, {lamp("Lamp")});
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_TRUE(scene.lights[0].fromModel);
    open(scene, m.plain);
    ASSERT_EQ(scene.lights.size(), starterScene().lights.size()) << "the glTF's lamp lit the next model";
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        EXPECT_EQ(scene.lights[i].id, starterScene().lights[i].id);
        EXPECT_FALSE(scene.lights[i].fromModel);
    }

    // A light the user added beside the model's is theirs: it stays, alone.
    open(scene, m.textured, {lamp("Lamp")});
    scene.lights.push_back(Light("mine"));
    open(scene, m.plain);
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].id, "mine");
}

TEST(ModelReplace, UndoGivesBackExactlyWhatTheSceneHad) {
    TwoModels m;
    Scene scene = starterScene();
    open(scene, m.textured, {lamp("Lamp")});
    const Scene before = scene;
    LoadModelCommand load(m.plain, modelMaterials(m.plain), ModelMaterials::Replace);
    load.apply(scene);
    ASSERT_NE(scene, before);
    load.undo(scene);
    EXPECT_EQ(scene, before);
}

TEST(ModelReplace, OlderSessionsFreshLoadsKeepTheirMeaningAndNewOnesSayTheyReplace) {
    TwoModels m;
    // "fresh": true alone is what sessions said before: the scene's default stays, maps and all.
    Scene old = starterScene();
    open(old, m.textured, {}, ModelMaterials::Fresh);
    open(old, m.plain, {}, ModelMaterials::Fresh);
    EXPECT_TRUE(old.material().maps[MapSlot::Diffuse]);

    const Json written = LoadModelCommand(m.plain, {}, ModelMaterials::Replace).toJson(m.dir.path());
    EXPECT_EQ(written.value("replaces_model", false), true);
    EXPECT_EQ(written.value("fresh", false), true);
    const JsonContext context{"s.json", m.dir.path(), nullptr};
    const Place place(context, "events[0]");
    Scene replayed = starterScene();
    open(replayed, m.textured);
    commandFromJson(written, place)->apply(replayed);
    EXPECT_FALSE(replayed.material().maps[MapSlot::Diffuse]);

    Json fresh = written;
    fresh.erase("replaces_model");
    Scene legacy = starterScene();
    open(legacy, m.textured);
    commandFromJson(fresh, place)->apply(legacy);
    EXPECT_TRUE(legacy.material().maps[MapSlot::Diffuse]);
}

TEST(ModelReplace, WhereAThingCameFromIsKeptInSceneFilesButNotInPresetsOrRigs) {
    TwoModels m;
    Scene scene = starterScene();
    open(scene, m.textured, {lamp("Lamp")});
    const Json json = toJson(scene, m.dir.path());
    EXPECT_EQ(json["materials"]["default"].value("from_model", false), true);
    const JsonContext context{"s.json", m.dir.path(), nullptr};
    const Scene back = sceneFromJson(json, Place(context, "scene"));
    EXPECT_TRUE(back.material().fromModel);
    ASSERT_EQ(back.lights.size(), 1u);
    EXPECT_TRUE(back.lights[0].fromModel);
    EXPECT_EQ(back, scene);

    EXPECT_FALSE(toJson(scene.material()).contains("from_model")) << "a preset is the user's";
    const LightRig rig = lightRigOf(scene, "saved");
    EXPECT_FALSE(rig.lights[0].fromModel) << "a rig saved from the scene is the user's";
}

TEST(SceneDifference, TakesAwayWhatTheTargetLacksAMapIncluded) {
    TwoModels m;
    Scene scene = starterScene();
    open(scene, m.textured);
    ASSERT_TRUE(scene.material().maps[MapSlot::Diffuse]);
    CompositeCommand newScene("New scene", sceneDifference(scene, starterScene()));
    newScene.apply(scene);
    EXPECT_FALSE(scene.material().maps[MapSlot::Diffuse]) << "File > New kept the teapot's map_Kd";
    EXPECT_EQ(scene, starterScene());
}


// Ticking "headlight" on a placed light read its world position as camera space: it jumped.
TEST(Headlight, SwitchingKeepsTheLightWhereItIsInTheWorld) {
    const Scene scene = starterScene();
    for (const LightKind kind : {LightKind::Point, LightKind::Spot, LightKind::Directional}) {
        Light placed("lamp", {1.5f, 2.0f, -0.5f});
        placed.kind = kind;
        placed.direction = {0.2f, -1.0f, 0.3f};
        const Light head = withHeadlight(placed, true, scene.camera);
        EXPECT_TRUE(head.headlight);
        const auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-4f; };
        EXPECT_TRUE(near(lightWorldPosition(head, scene.camera), placed.position)) << toString(kind);
        EXPECT_TRUE(near(lightWorldDirection(head, scene.camera), lightWorldDirection(placed, scene.camera))) << toString(kind);
        EXPECT_FALSE(near(head.position, placed.position)) << "the camera's frame is not the world's here";
        const Light back = withHeadlight(head, false, scene.camera);
        EXPECT_TRUE(near(back.position, placed.position));
        EXPECT_TRUE(near(back.direction, placed.direction));
    }
    EXPECT_FALSE(hasViewportMarker(withHeadlight(Light("h"), true, scene.camera)));
}

namespace {

// A box of `size`, each face made of square-ish quads of about `cell` (a real mesh's triangles
// are of one size), wound outward; `openFront` leaves out the +Z face and turns the rest inward,
// as a room's walls are (the Cornell box); `backCell` makes the -Z face finer (a head is finer
// than a rump).
MeshData boxMesh(glm::vec3 size, bool openFront, float cell = 0.25f, float backCell = 0.0f) {
    MeshData mesh;
    const glm::vec3 s = size * 0.5f;
    // The face through `corner` spanned by `u` and `v` (u x v is its outward normal).
    const auto face = [&](glm::vec3 corner, glm::vec3 u, glm::vec3 v, float step) {
        const int nu = std::max(1, static_cast<int>(std::ceil(glm::length(u) / step)));
        const int nv = std::max(1, static_cast<int>(std::ceil(glm::length(v) / step)));
        const glm::vec3 normal = glm::normalize(glm::cross(u, v)) * (openFront ? -1.0f : 1.0f);
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j) {
                const glm::vec3 a = corner + u * (static_cast<float>(i) / static_cast<float>(nu)) + v * (static_cast<float>(j) / static_cast<float>(nv));
                const glm::vec3 du = u / static_cast<float>(nu), dv = v / static_cast<float>(nv);
                const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
                for (const glm::vec3 p : {a, a + du, a + du + dv, a + dv}) mesh.vertices.push_back(Vertex{p, normal});
                const std::array<std::uint32_t, 6> outward{0, 1, 2, 0, 2, 3}, inward{0, 2, 1, 0, 3, 2};
                for (const std::uint32_t k : openFront ? inward : outward) mesh.indices.push_back(base + k);
            }
    };
    const glm::vec3 X(size.x, 0, 0), Y(0, size.y, 0), Z(0, 0, size.z);
    face({-s.x, -s.y, -s.z}, Y, X, backCell > 0.0f ? backCell : cell); // back (-Z)
    if (!openFront) face({-s.x, -s.y, s.z}, X, Y, cell);              // front (+Z)
    face({-s.x, -s.y, -s.z}, Z, Y, cell);                              // left (-X)
    face({s.x, -s.y, -s.z}, Y, Z, cell);                               // right (+X)
    face({-s.x, s.y, -s.z}, Z, X, cell);                               // top (+Y)
    face({-s.x, -s.y, -s.z}, X, Z, cell);                              // bottom (-Y)
    mesh.bounds = {-s, s};
    return mesh;
}

} // namespace

// Framing picked the cow's back (broadside: more area faces the eye) and the helmet's top.
TEST(Framing, AClosedModelFromThreeQuartersOrItsDetailedEndAnOpenOneFromItsOpenSideAGltfOneFromPlusZ) {
    const glm::vec3 threeQuarter = viewDirection(CameraView::ThreeQuarter);
    Scene scene = starterScene();
    scene.model = {Primitive::Sphere, "/models/long.obj"};
    const MeshData longBox = boxMesh({1.0f, 1.0f, 6.0f}, false); // a cow: long along Z, seen broadside from +-X
    EXPECT_LT(glm::length(showingDirection(scene, longBox) - threeQuarter), 1e-5f) << "a closed model turned to its broad side";
    const MeshData room = boxMesh({2.0f, 2.0f, 2.0f}, true);
    const glm::vec3 roomView = showingDirection(scene, room);
    EXPECT_GT(roomView.z, 0.5f) << "the room is seen from its open front";
    // A closed model with a finely made end (a head) is seen from that end.
    EXPECT_LT(showingDirection(scene, boxMesh({2.0f, 1.0f, 3.0f}, false, 0.25f, 0.05f)).z, -0.5f) << "not seen from its detailed end";
    // Turned to open towards -Z, an OBJ room is seen from there; a glTF model is seen from +Z,
    // the side glTF says faces the viewer, whatever its shape.
    scene.transform.rotateDeg.y = 180.0f;
    EXPECT_LT(showingDirection(scene, room).z, -0.5f) << "the turned room is seen from its open side";
    scene.model = {Primitive::Sphere, "/models/helmet.glb"};
    EXPECT_LT(glm::length(showingDirection(scene, room) - threeQuarter), 1e-5f);
}

// History labelled a map's replace and its removal alike ("map_Kd (default)").
TEST(HistoryLabels, AMapsReplacementNamesTheImageAndItsRemovalSaysSo) {
    EXPECT_EQ(SetPropertyCommand("materials.default.map_Kd", Json{{"file", "/textures/wood.png"}}).label(), "map_Kd wood.png (default)");
    EXPECT_EQ(SetPropertyCommand("materials.default.map_Kd", nullptr).label(), "Remove map_Kd (default)");
    EXPECT_EQ(SetPropertyCommand("materials.default.kd", 0.5).label(), "kd 0.5 (default)");
}

// OBJ export named the source textures by ../../ paths: the exported folder did not stand alone.
TEST(ObjExportMaps, EachImageIsCopiedBesideTheMtlByDefaultOrNamedWhereItIs) {
    TempDir dir;
    std::filesystem::create_directories(dir / "a");
    std::filesystem::create_directories(dir / "b");
    std::filesystem::create_directories(dir / "out");
    writeText(dir / "a" / "wood.ppm", "P3\n1 1\n255\n200 100 50\n");
    writeText(dir / "b" / "wood.ppm", "P3\n1 1\n255\n10 20 30\n"); // another image of the same name
    writeText(dir / "out" / "beside.ppm", "P3\n1 1\n255\n1 2 3\n");  // one already where the MTL goes
    Scene scene = starterScene();
    scene.material().maps[MapSlot::Ambient] = TextureMap{(dir / "b" / "wood.ppm").string()};
    scene.material().maps[MapSlot::Diffuse] = TextureMap{(dir / "a" / "wood.ppm").string()};
    scene.material().maps[MapSlot::Specular] = TextureMap{(dir / "out" / "beside.ppm").string()};
    const MeshData mesh = makePrimitive(Primitive::Sphere);

    const ObjExport copied = exportObj(scene, mesh, "scene.mtl", dir / "out");
    ASSERT_EQ(copied.images.size(), 2u) << "an image already beside the MTL is not copied";
    EXPECT_EQ(copied.images[0].path, dir / "out" / "scene-wood.ppm"); // map_Ka's, first in slot order
    EXPECT_EQ(copied.images[1].path, dir / "out" / "scene-wood-2.ppm");
    EXPECT_EQ(copied.images[1].bytes, phong::test::readText(dir / "a" / "wood.ppm")); // byte for byte
    EXPECT_NE(copied.mtl.find("map_Ka scene-wood.ppm"), std::string::npos) << copied.mtl;
    EXPECT_NE(copied.mtl.find("map_Kd scene-wood-2.ppm"), std::string::npos) << copied.mtl;
    EXPECT_NE(copied.mtl.find("map_Ks beside.ppm"), std::string::npos) << copied.mtl;
    EXPECT_EQ(copied.mtl.find(".."), std::string::npos) << copied.mtl;

    // A copy never takes the name of an image the scene is drawn with.
    Scene clash = scene;
    writeText(dir / "out" / "scene-wood.ppm", "P3\n1 1\n255\n9 9 9\n");
    clash.material().maps[MapSlot::Specular] = TextureMap{(dir / "out" / "scene-wood.ppm").string()};
    const ObjExport careful = exportObj(clash, mesh, "scene.mtl", dir / "out");
    for (const ExportedImage& image : careful.images) EXPECT_NE(image.path, dir / "out" / "scene-wood.ppm");
    std::filesystem::remove(dir / "out" / "scene-wood.ppm");

    const ObjExport referenced = exportObj(scene, mesh, "scene.mtl", dir / "out", MapFiles::Reference);
    EXPECT_TRUE(referenced.images.empty());
    EXPECT_NE(referenced.mtl.find("../a/wood.ppm"), std::string::npos) << referenced.mtl;

    // Written and read back: the maps are the copies, which are there.
    writeObj(scene, mesh, dir / "out" / "scene.obj");
    const MaterialMap back = modelMaterials(ModelSource{Primitive::Sphere, (dir / "out" / "scene.obj").string()});
    ASSERT_TRUE(back.count("default"));
    const std::string kd = back.at("default").maps[MapSlot::Diffuse]->path;
    EXPECT_EQ(std::filesystem::path(kd), dir / "out" / "scene-wood-2.ppm");
    EXPECT_TRUE(std::filesystem::exists(kd));
}

// The phong-material format: round trips, the built-in library, bad input, atomic saving.
#include "phong/core/atomic_file.h"
#include "phong/core/mtl.h"
#include "phong/core/preset.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

using namespace phong;
using phong::test::TempDir;
using phong::test::writeText;

namespace {

std::string errorOf(const std::filesystem::path& path) {
    try {
        loadPreset(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(Preset, BuiltinLibraryHasTheClassicMaterials) {
    const auto& library = builtinMaterials();
    ASSERT_GE(library.size(), 12u);
    for (const char* name : {"Brass", "Bronze", "Chrome", "Copper", "Gold", "Silver", "Pewter", "Emerald", "Jade",
                             "Obsidian", "Pearl", "Ruby", "Turquoise", "Red Plastic", "Black Rubber"}) {
        EXPECT_TRUE(std::any_of(library.begin(), library.end(), [&](const Material& m) { return m.name == name; })) << name;
    }
    // Gold: diffuse 0.75164 0.60648 0.22648 splits into kd = 0.75164 and Od = K / kd.
    const Material& gold = *std::find_if(library.begin(), library.end(), [](const Material& m) { return m.name == "Gold"; });
    EXPECT_NEAR(gold.kd, 0.75164f, 1e-6f);
    EXPECT_NEAR(gold.Od.r, 1.0f, 1e-6f);
    EXPECT_NEAR(gold.kd * gold.Od.g, 0.60648f, 1e-6f);
    EXPECT_NEAR(gold.n, 0.4f * 128.0f, 1e-4f);
}

TEST(Preset, EveryBuiltinRoundTripsThroughAFile) {
    TempDir dir;
    for (const Material& m : builtinMaterials()) {
        const auto path = dir / (presetSlug(m.name) + ".json");
        savePreset(path, m);
        Diagnostics d;
        EXPECT_EQ(loadPreset(path, &d), m) << m.name;
        EXPECT_TRUE(d.warnings.empty()) << m.name;
    }
}

TEST(Preset, FileHasTheDocumentedShape) {
    const Json j = presetToJson(builtinMaterials().front());
    EXPECT_EQ(j["format"], "phong-material");
    EXPECT_EQ(j["version"], 1);
    for (const char* key : {"name", "Oa", "Od", "Os", "ka", "kd", "ks", "n"}) EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["Oa"].size(), 3u);
}

TEST(Preset, OutOfRangeValuesAreClampedWithAWarning) {
    TempDir dir;
    writeText(dir / "p.json", R"({"format":"phong-material","version":1,"name":"Hot","kd":1.3,"n":0,"Od":[2,0.5,-1]})");
    Diagnostics d;
    const Material m = loadPreset(dir / "p.json", &d);
    EXPECT_EQ(m.kd, 1.0f);
    EXPECT_EQ(m.n, kShininessMin); // n = 0 would make pow(0, 0)
    EXPECT_EQ(m.Od, glm::vec3(1.0f, 0.5f, 0.0f));
    ASSERT_EQ(d.warnings.size(), 4u);
    EXPECT_TRUE(std::any_of(d.warnings.begin(), d.warnings.end(), [](const std::string& w) {
        return w.find("p.json: kd: 1.3 is outside [0, 1], clamped to 1") != std::string::npos;
    })) << d.warnings[0];
}

TEST(Preset, UnknownKeysAreIgnoredWithAWarningAndMissingKeysTakeDefaults) {
    TempDir dir;
    writeText(dir / "p.json", R"({"format":"phong-material","version":1,"name":"X","glossiness":3})");
    Diagnostics d;
    const Material m = loadPreset(dir / "p.json", &d);
    EXPECT_EQ(m.kd, Material{}.kd);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("glossiness"), std::string::npos);
}

TEST(Preset, BadFilesGiveAnErrorNamingTheFileAndThePlace) {
    TempDir dir;
    const auto check = [&](const std::string& text, const std::string& expected) {
        writeText(dir / "bad.json", text);
        const std::string error = errorOf(dir / "bad.json");
        EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
        EXPECT_NE(error.find(expected), std::string::npos) << "expected '" << expected << "' in: " << error;
    };
    check("this is not json", "not valid JSON");
    check(R"({"format":"phong-material","version":1,"kd":0.5)", "not valid JSON"); // truncated
    check(R"({"format":"phong-material","version":1,"kd":"high"})", "kd: expected a number");
    check(R"({"format":"phong-material","version":1,"Od":[1,0]})", "Od: expected 3 numbers");
    check(R"({"format":"phong-material","version":1,"Od":[1,0,"x"]})", "Od[2]: expected a number");
    check(R"({"format":"phong-material","version":1,"ks":1e999})", "1e999");
    check(R"({"format":"phong-session","version":1})", "format: expected \"phong-material\"");
    check(R"({"format":"phong-material","version":7})", "newer than this build reads");
    check(R"({"version":1})", "missing \"format\"");
    check(R"([1,2,3])", "expected an object");
    EXPECT_NE(errorOf(dir / "missing.json").find("missing.json: no such file"), std::string::npos);
}

TEST(Preset, LibraryListsSavesAndRemoves) {
    TempDir dir;
    const PresetLibrary library(dir / "presets");
    EXPECT_TRUE(library.list().empty()); // the folder does not exist yet
    Material m = builtinMaterials()[2];
    m.name = "My Chrome!";
    library.save(m);
    EXPECT_TRUE(library.contains("My Chrome!"));
    EXPECT_EQ(library.pathFor("My Chrome!").filename(), "my-chrome.json");
    writeText(dir / "presets" / "broken.json", "{");
    Diagnostics d;
    const auto listed = library.list(&d);
    ASSERT_EQ(listed.size(), 1u);
    EXPECT_EQ(listed[0], m);
    ASSERT_EQ(d.warnings.size(), 1u); // the broken file is reported and skipped
    EXPECT_NE(d.warnings[0].find("broken.json"), std::string::npos);
    EXPECT_TRUE(library.remove("My Chrome!"));
    EXPECT_FALSE(library.contains("My Chrome!"));
}

TEST(Preset, LibraryRenamesAndFindsFreeNames) {
    TempDir dir;
    const PresetLibrary library(dir / "presets");
    Material m = builtinMaterials()[2];
    m.name = "Chrome";
    library.save(m);
    EXPECT_EQ(library.unusedName("Chrome"), "Chrome 2");
    EXPECT_EQ(library.unusedName("Brass"), "Brass");

    const Material renamed = library.rename("Chrome", "Mirror");
    EXPECT_EQ(renamed.name, "Mirror");
    EXPECT_FALSE(library.contains("Chrome"));
    ASSERT_EQ(library.list().size(), 1u);
    Material expected = m;
    expected.name = "Mirror";
    EXPECT_EQ(library.list()[0], expected); // the values travel with the name

    // A change of case keeps the file: it is rewritten, not removed.
    library.rename("Mirror", "MIRROR");
    ASSERT_EQ(library.list().size(), 1u);
    EXPECT_EQ(library.list()[0].name, "MIRROR");

    // Onto another preset's file: refused, both stay.
    m.name = "Gold";
    library.save(m);
    EXPECT_THROW(library.rename("MIRROR", "gold"), InputError);
    EXPECT_EQ(library.list().size(), 2u);
    EXPECT_THROW(library.rename("Nothing here", "Other"), InputError);
    EXPECT_THROW(library.rename("Gold", ""), InputError);
    EXPECT_EQ(library.unusedName("Gold"), "Gold 2");
}

TEST(AtomicFile, ReplacesTheWholeFileAndLeavesNoTemporaryBehind) {
    TempDir dir;
    writeText(dir / "f.json", "old contents that are longer than the new ones");
    writeFileAtomically(dir / "f.json", "new");
    EXPECT_EQ(phong::test::readText(dir / "f.json"), "new");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 1);
}

TEST(AtomicFile, AFailedSaveKeepsNothingHalfWrittenAndSaysWhere) {
    TempDir dir;
    try {
        writeFileAtomically(dir / "no-such-folder" / "f.json", "x");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-folder/f.json"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "no-such-folder"));
}

TEST(Mtl, ImportExportImportGivesTheSameMaterials) {
    TempDir dir;
    writeText(dir / "three.mtl", "newmtl red wall\nKa 0.1 0.02 0.02\nKd 0.6 0.1 0.1\nKs 0.3 0.3 0.3\nNs 40\n"
                                 "newmtl red wall\nKd 0.2 0.8 0.2\nNs 8\nillum 1\n"
                                 "newmtl glass\nKd 0.1 0.1 0.12\nKs 1 1 1\nNs 900\nillum 7\nd 0.25\n");
    Diagnostics d;
    const std::vector<Material> first = loadMtl(dir / "three.mtl", &d);
    ASSERT_EQ(first.size(), 3u);
    EXPECT_FLOAT_EQ(first[0].ka, 0.1f);  // no illum line: the full equation
    EXPECT_FLOAT_EQ(first[0].ks, 0.3f);
    EXPECT_FLOAT_EQ(first[1].ks, 0.0f); // illum 1: no highlight
    std::string all;
    for (const std::string& w : d.warnings) all += w + "\n";
    EXPECT_NE(all.find("\"glass\": illum 7 (reflection, refraction or ray tracing) has no Phong meaning"), std::string::npos) << all;
    EXPECT_FLOAT_EQ(first[2].d, 0.25f) << "d is the material's opacity (drawn blended)";
    EXPECT_EQ(all.find("transparency"), std::string::npos) << "d is drawn now: no warning: " << all;
    writeText(dir / "again.mtl", materialsToMtl(first));
    const std::vector<Material> second = loadMtl(dir / "again.mtl");
    ASSERT_EQ(second.size(), 3u);
    EXPECT_FLOAT_EQ(second[2].d, 0.25f) << "export writes d";
    EXPECT_EQ(second[0].name, "red_wall");
    EXPECT_EQ(second[1].name, "red_wall_2"); // names stay unique in the file
    for (std::size_t i = 0; i < 3; ++i) {
        for (const auto& [a, b] : {std::pair{first[i].Oa, second[i].Oa}, {first[i].Od, second[i].Od}, {first[i].Os, second[i].Os}})
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-6f) << i;
        EXPECT_NEAR(first[i].ka, second[i].ka, 1e-6f) << i;
        EXPECT_NEAR(first[i].kd, second[i].kd, 1e-6f) << i;
        EXPECT_NEAR(first[i].ks, second[i].ks, 1e-6f) << i;
        EXPECT_FLOAT_EQ(first[i].n, second[i].n) << i;
    }
}

TEST(Mtl, ExportThenImportGivesTheSameMaterial) {
    TempDir dir;
    const Material& pearl = builtinMaterials()[10];
    saveMtl(dir / "pearl.mtl", pearl);
    const std::vector<Material> back = loadMtl(dir / "pearl.mtl");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_NEAR(back[0].kd, pearl.kd, 1e-5f);
    EXPECT_NEAR(back[0].Od.g, pearl.Od.g, 1e-5f);
    EXPECT_NEAR(back[0].n, pearl.n, 1e-3f);
    writeText(dir / "empty.mtl", "# nothing\n");
    EXPECT_THROW(loadMtl(dir / "empty.mtl"), InputError);
    EXPECT_THROW(loadMtl(dir / "missing.mtl"), InputError);
}

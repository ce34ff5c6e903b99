// --export-material three (three.js's MeshPhongMaterial JSON) of names JSON cannot hold as they
// are: a Latin-1 MTL's "Caf\xe9" was an internal error (exit 4: nlohmann refuses invalid UTF-8).
#include "phong/core/diagnostics.h"
#include "phong/core/material.h"
#include "phong/core/three_export.h"

#include <gtest/gtest.h>

using namespace phong;

TEST(ThreeExport, ANameThatIsNotUtf8IsWrittenAsLatin1ReadsIt) {
    EXPECT_EQ(validUtf8("Caf\xe9"), "Caf\xc3\xa9");
    EXPECT_EQ(validUtf8("Caf\xc3\xa9"), "Caf\xc3\xa9") << "valid UTF-8 stays as it is";
    Material m;
    m.name = "Caf\xe9 cr\xe8me";
    const ThreeExport three = materialToThreeJson(m);
    EXPECT_EQ(three.json["name"], "Caf\xc3\xa9 cr\xc3\xa8me");
    EXPECT_NO_THROW((void)three.json.dump(2));
}

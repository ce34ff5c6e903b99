// The file browser's picture of a panorama (app/image/panorama_thumbnail.h): box-filtered to
// width x width/2, exposed to a log-average luminance of 0.18, PBR Neutral, sRGB.
#include "panorama_thumbnail.h"

#include "phong/core/display.h"
#include "phong/core/reference.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace phong;

namespace {

EnvironmentImage uniform(int width, int height, glm::vec3 radiance) {
    return EnvironmentImage{width, height, std::vector<glm::vec3>(static_cast<std::size_t>(width * height), radiance)};
}

std::uint8_t shownGrey(float linear) {
    const glm::vec3 shown = encodeOutput(OutputEncoding::Srgb, applyToneMap(ToneMap::Neutral, glm::vec3(linear)));
    return static_cast<std::uint8_t>(std::lround(shown.r * 255.0f));
}

} // namespace

TEST(PanoramaThumbnail, ADimRoomAndABrightNoonBothShowAtTheKeysGreyAtHalfTheWidth) {
    for (const float radiance : {0.01f, 1.0f, 500.0f}) {
        const Image t = panoramaThumbnail(uniform(512, 256, glm::vec3(radiance)), 128);
        ASSERT_EQ(t.width, 128);
        ASSERT_EQ(t.height, 64);
        // 0.18 after exposure, less the 1e-4 that keeps log(0) away (a tenth of a grey level at 0.01).
        const float exposed = 0.18f * radiance / (radiance + 1e-4f);
        for (const auto& [x, y] : {std::pair{0, 0}, std::pair{127, 63}, std::pair{64, 31}})
            EXPECT_NEAR(t.pixel(x, y)[0], shownGrey(exposed), 1) << radiance << " at " << x << "," << y;
    }
}

TEST(PanoramaThumbnail, EachTexelIsTheMeanOfTheTexelsItCovers) {
    // The left half in columns alternating 0.1 and 0.3, the right half 0.2: each thumbnail texel
    // covers two columns, so both halves hold 0.2 and show the same grey (the key's: every texel
    // is 0.2, so the log average is too).
    EnvironmentImage halves = uniform(256, 128, glm::vec3(0.2f));
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) halves.texels[static_cast<std::size_t>(y * 256 + x)] = glm::vec3(x % 2 ? 0.3f : 0.1f);
    const Image t = panoramaThumbnail(halves, 128);
    EXPECT_EQ(t.pixel(10, 10)[0], t.pixel(100, 10)[0]) << "the stripes' mean is the right half's";
    EXPECT_EQ(t.pixel(10, 10)[0], t.pixel(11, 10)[0]) << "no stripes left";
    EXPECT_NEAR(t.pixel(10, 10)[0], shownGrey(0.18f * 0.2f / (0.2f + 1e-4f)), 1);
    // A panorama narrower than asked keeps its own width.
    EXPECT_EQ(panoramaThumbnail(uniform(64, 32, glm::vec3(1.0f)), 256).width, 64);
}

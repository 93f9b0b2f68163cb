// FOG_START / FOG_LENGTH / FOG_COLOR lines after the last camera (or light), with no #FOG
// header: the scene's fog, with a warning (xinbat007's SM.txt ends so).
#include <gtest/gtest.h>

#include <string>

#include "formats/sm.h"
#include "parsed.h"
#include "support.h"

namespace phong {
namespace {
using test::expectError;
using test::expectOneWarning;

using Parsed = test::ParsedSm;
Parsed parse(const std::string& text) { return test::parseSmText(text); }

const std::string kCameras =
    "#Cameras: 1\nID 0\nNEAR 0.1\nFAR 10000.0\nFOV 0.785\nPOSITION 1.0, 10.0, 12.0\n"
    "TARGET 1.0, 8.0, 0.0\n";

TEST(HeaderlessFog, FogLinesAfterTheCamerasAreTheScenesFog) {
  Parsed p = parse(kCameras + "\nFOG_START 10.0\nFOG_LENGTH 200.0\n");
  expectOneWarning(p, 9,
                   {"FOG_START in #Cameras", "no #FOG header", "scene's linear fog",
                    "white where no FOG_COLOR"});
  ASSERT_TRUE(p.sm.fog);
  EXPECT_EQ(p.sm.fog->start, 10.0f);
  EXPECT_EQ(p.sm.fog->range, 200.0f);
  EXPECT_EQ(p.sm.fog->color, glm::vec4(1.0f));
  // The camera keeps its own values.
  ASSERT_EQ(p.sm.cameras.size(), 1u);
  EXPECT_EQ(p.sm.cameras[0].farPlane, 10000.0f);
}

TEST(HeaderlessFog, AColourLineGivesItsColour) {
  Parsed p = parse(kCameras + "FOG_COLOR 0.5, 0.6, 0.7\nFOG_START 1\nFOG_RANGE 5\n");
  EXPECT_EQ(p.diags.errorCount(), 0u) << format(p.diags);
  ASSERT_TRUE(p.sm.fog);
  EXPECT_EQ(glm::vec3(p.sm.fog->color), glm::vec3(0.5f, 0.6f, 0.7f));
  EXPECT_EQ(p.sm.fog->range, 5.0f);
}

TEST(HeaderlessFog, AfterTheLightsToo) {
  Parsed p = parse(
      "#LIGHTS: 1\nAmbientColor 1, 1, 1\nAmbientWeight 0.2\nID 0\nPOS/DIR 0, -1, 0\n"
      "TYPE DIRECTIONAL\nCOLOR 1, 1, 1\nFOG_START 3\nFOG_LENGTH 30\n");
  expectOneWarning(p, 8, {"FOG_START in #LIGHTS"});
  ASSERT_TRUE(p.sm.fog);
  EXPECT_EQ(p.sm.fog->start, 3.0f);
}

TEST(HeaderlessFog, TogetherWithAFogSectionIsAnError) {
  Parsed p = parse("#FOG\nSTART 1\nRANGE 2\n" + kCameras + "FOG_START 10.0\n");
  expectError(p, 11, {"FOG_START outside #FOG", "already given by the #FOG section at line 1"});
}

TEST(HeaderlessFog, AFogSectionAfterThemIsAnError) {
  Parsed p = parse(kCameras + "FOG_START 10.0\n#FOG\nSTART 1\n");
  expectError(p, 9, {"#FOG after FOG_* lines", "line 8"});
}

TEST(HeaderlessFog, InAnObjectTheyStayTheObjectsOwn) {
  Parsed p = parse("#Objects: 1\nID 0\nMODEL 0\nSHADER 0\nFOG_START 10\nFOG_LENGTH 10\n");
  EXPECT_EQ(p.diags.items().size(), 0u) << format(p.diags);
  EXPECT_FALSE(p.sm.fog);
  ASSERT_EQ(p.sm.objects.size(), 1u);
  ASSERT_TRUE(p.sm.objects[0].fog);
  EXPECT_EQ(p.sm.objects[0].fog->start, 10.0f);
}

}  // namespace
}  // namespace phong

#include "plants/terrain/terrain_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "plants/terrain/terrain.h"

namespace marlo::plants {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::filesystem::path kTerrains = std::filesystem::path(MARLO_SOURCE_DIR) / "models/terrains";

std::string ErrorOf(const std::string& text) {
  try {
    Terrain::FromYamlString(text, "probe.yaml");
  } catch (const TerrainError& e) {
    EXPECT_THAT(e.what(), StartsWith("probe.yaml: "));
    return e.what();
  }
  ADD_FAILURE() << "no TerrainError for:\n" << text;
  return "";
}

TEST(TerrainYamlTest, ShippedExamplesLoad) {
  EXPECT_EQ(Terrain::FromYamlFile(kTerrains / "flat.yaml"), Terrain::Flat(0));

  const Terrain up = Terrain::FromYamlFile(kTerrains / "slope_up10.yaml");
  ASSERT_EQ(up.kind(), TerrainKind::kSlope);
  EXPECT_EQ(up.slope().angle_deg, 10);
  EXPECT_NEAR(up.Height(3, 0), std::tan(10 * std::numbers::pi / 180), 1e-15);
  const Terrain down = Terrain::FromYamlFile(kTerrains / "slope_down10.yaml");
  EXPECT_NEAR(down.Height(3, 0), -std::tan(10 * std::numbers::pi / 180), 1e-15);

  const Terrain waves = Terrain::FromYamlFile(kTerrains / "wave_field.yaml");
  ASSERT_EQ(waves.kind(), TerrainKind::kWaveField);
  EXPECT_EQ(waves.wave_field().amplitude_x, 0.05);
  EXPECT_EQ(waves.wave_field().wavelength_y, 1.5);

  const Terrain blocks = Terrain::FromYamlFile(kTerrains / "random_blocks.yaml");
  ASSERT_EQ(blocks.kind(), TerrainKind::kRandomBlocks);
  EXPECT_EQ(blocks.random_blocks().seed, 2017u);
  EXPECT_EQ(blocks.StepEdges().size(), 40u);
}

TEST(TerrainYamlTest, ToYamlRoundTripsEveryKind) {
  SlopeTerrain slope;
  slope.angle_deg = -7.3;
  slope.heading_deg = 12.5;
  slope.start = 0.1;
  slope.whole_plane = true;
  WaveFieldTerrain wave;
  wave.amplitude_x = 0.0123456789;
  wave.wavelength_x = 1.1;
  wave.phase_y = 1.0 / 3.0;
  wave.amplitude_y = 0.02;
  RandomBlocksTerrain blocks;
  blocks.seed = 18446744073709551615ull;
  blocks.max_step = 0.031;
  for (const Terrain& terrain : {Terrain::Flat(-0.3), Terrain::Slope(slope),
                                 Terrain::WaveField(wave), Terrain::RandomBlocks(blocks)}) {
    const std::string text = terrain.ToYaml();
    const Terrain back = Terrain::FromYamlString(text, "round trip");
    EXPECT_TRUE(back == terrain) << text;
    EXPECT_EQ(back.Height(2.345, -0.67), terrain.Height(2.345, -0.67)) << text;
  }
}

TEST(TerrainYamlTest, OmittedKeysTakeTheirDefaults) {
  const Terrain terrain =
      Terrain::FromYamlString("terrain: {type: random_blocks, seed: 9}", "inline");
  RandomBlocksTerrain expected;
  expected.seed = 9;
  EXPECT_TRUE(terrain.random_blocks() == expected);
}

TEST(TerrainYamlTest, EmbeddedBlockThroughTheNodeEntryPoint) {
  const YAML::Node scenario = YAML::Load(
      "scenario:\n  duration: 10\n  terrain:\n    type: wave_field\n    amplitude_x: 0.04\n"
      "    wavelength_x: 2\n    amplitude: 0.05\n");
  try {
    TerrainFromYamlNode(scenario["scenario"]["terrain"], "walk.yaml", "scenario.terrain");
    FAIL() << "no exception";
  } catch (const TerrainError& e) {
    EXPECT_THAT(e.what(),
                StartsWith("walk.yaml: scenario.terrain.amplitude (line 7): unknown key"));
    EXPECT_THAT(e.what(), HasSubstr("for a wave_field terrain"));
    EXPECT_THAT(e.what(), HasSubstr("amplitude_x"));
  }
  const YAML::Node good = YAML::Load("type: flat\nheight: 0.5\n");
  EXPECT_EQ(TerrainFromYamlNode(good, "inline").Height(0, 0), 0.5);
  EXPECT_EQ(TerrainFromYamlNode(TerrainToYamlNode(Terrain::Flat(0.2)), "x"), Terrain::Flat(0.2));
}

TEST(TerrainYamlTest, ErrorsNameTheFileKeyAndLine) {
  EXPECT_EQ(ErrorOf("terrain:\n  type: slope\n  angle_deg: 30\n"),
            "probe.yaml: terrain.angle_deg (line 3): expected a value in [-25, 25] deg, found 30");
  EXPECT_EQ(ErrorOf("terrain:\n  type: wave_field\n  amplitude_x: tall\n"),
            "probe.yaml: terrain.amplitude_x (line 3): expected a number, found \"tall\"");
  EXPECT_EQ(ErrorOf("terrain:\n  type: wave_field\n  wavelength_x: [1, 2]\n"),
            "probe.yaml: terrain.wavelength_x (line 3): expected a number, found a sequence");
  EXPECT_THAT(ErrorOf("terrain:\n  type: hills\n"),
              HasSubstr("terrain.type (line 2): unknown terrain type \"hills\""));
  EXPECT_THAT(ErrorOf("terrain:\n  height: 1\n"), HasSubstr("terrain.type (line 2): missing key"));
  EXPECT_THAT(ErrorOf("terrain:\n  type: random_blocks\n  seed: -4\n"),
              HasSubstr("terrain.seed (line 3): expected a non-negative integer"));
  EXPECT_THAT(ErrorOf("terrain:\n  type: random_blocks\n  seed: 1.5\n"),
              HasSubstr("expected a non-negative integer"));
  EXPECT_THAT(ErrorOf("terrain:\n  type: slope\n  whole_plane: maybe\n"),
              HasSubstr("terrain.whole_plane (line 3): expected true or false, found \"maybe\""));
  EXPECT_THAT(ErrorOf("terrain:\n  type: flat\n  height: .nan\n"),
              HasSubstr("terrain.height (line 3): expected a finite number"));
  EXPECT_THAT(ErrorOf("terrain:\n  type: random_blocks\n  block_length: 0.1\n  ramp_length: 0.2\n"),
              HasSubstr("terrain.ramp_length (line 4): expected a ramp shorter than block_length"));
  EXPECT_THAT(ErrorOf("terrain:\n  type: wave_field\n  amplitude_y: 0.3\n  wavelength_y: 1\n"),
              HasSubstr("terrain.amplitude_y (line 3): the wave is too steep"));
  EXPECT_THAT(ErrorOf("terrain: flat\n"), HasSubstr("terrain (line 1): expected a mapping"));
  EXPECT_THAT(ErrorOf("ground:\n  type: flat\n"),
              HasSubstr("expected a mapping with the key 'terrain'"));
  EXPECT_THAT(ErrorOf("terrain:\n  type: flat\nrobot: marlo\n"),
              HasSubstr("robot (line 3): unknown top-level key"));
  EXPECT_THAT(ErrorOf("terrain:\n  type: [flat\n"), HasSubstr("YAML syntax error (line"));
}

TEST(TerrainYamlTest, MissingFile) {
  try {
    Terrain::FromYamlFile("/nonexistent/terrain.yaml");
    FAIL() << "no exception";
  } catch (const TerrainError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/terrain.yaml: cannot read the terrain file: no such file");
  }
}

}  // namespace
}  // namespace marlo::plants

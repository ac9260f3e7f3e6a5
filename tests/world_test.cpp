// world/: the static world's shapes and exact obstacle distance without the planner, and the
// OctoMap file loader's one-line errors.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <string>
#include <vector>

#include "world/obstacle_distance.hpp"
#include "world/octomap_file.hpp"
#include "world/plan_reference.hpp"

namespace lf::world {
namespace {

namespace fs = std::filesystem;

TEST(WorldObstacleDistance, MeasuresShapesAndAMap) {
  const Workspace workspace{Vec3(0, 0, 0), Vec3(6, 6, 2)};
  const std::vector<Obstacle> obstacles = {CylinderObstacle{Vec2(2, 2), 0.5, 0, 2},
                                           BoxObstacle{Vec3(4, 4, 0), Vec3(5, 5, 1)}};
  const ObstacleDistance distance(workspace, obstacles, nullptr, 3.0);
  EXPECT_NEAR(distance(Vec3(3, 2, 1)), 0.5, 1e-12);      // beside the pole
  EXPECT_NEAR(distance(Vec3(4.5, 3, 0.5)), 1.0, 1e-12);  // in front of the box
  EXPECT_DOUBLE_EQ(distance(Vec3(2, 2, 1)), 0.0);        // inside the pole
  EXPECT_DOUBLE_EQ(distance(Vec3(0.1, 5.9, 1)), 3.0);    // capped
  EXPECT_EQ(distance.primitive_count(), 2u);

  const auto map = read_octomap_file(fs::path(LF_SOURCE_DIR) / "examples/maps/arena.bt", "arena");
  const ObstacleDistance mapped(workspace, {}, map.get(), 3.0);
  EXPECT_GT(mapped.bounds().size(), 0u);  // one per occupied leaf
}

TEST(WorldOctomapFile, ErrorsNameTheFileAsWritten) {
  try {
    read_octomap_file("maps/x.txt", "maps/x.txt");
    ADD_FAILURE() << "read a .txt map";
  } catch (const MapFileError& error) {
    EXPECT_EQ(std::string(error.what()),
              "unsupported map file 'maps/x.txt' (expected a .bt or .ot file)");
  }
  try {
    read_octomap_file("/no/such/dir/m.bt", "m.bt");
    ADD_FAILURE() << "read a missing map";
  } catch (const MapFileError& error) {
    EXPECT_EQ(std::string(error.what()), "cannot read 'm.bt' (no such file)");
  }
}

TEST(WorldPlanReference, APieceRunsFromMidpointToMidpoint) {
  const ReferencePiece piece{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)};
  EXPECT_TRUE(piece.position(0).isApprox(Vec3(0.5, 0, 0)));
  EXPECT_TRUE(piece.position(1).isApprox(Vec3(1, 0.5, 0)));
  EXPECT_NEAR(piece.deviation_bound(), piece.second_difference().norm() / 8, 1e-15);
}

}  // namespace
}  // namespace lf::world

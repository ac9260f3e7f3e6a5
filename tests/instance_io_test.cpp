// Instance and solution JSON files: parsing, round trips, field-naming errors, OctoMap loading
// and the SVG drawing.
#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "planner/io/instance_json.hpp"
#include "planner/io/svg.hpp"
#include "tests/support/fleet_equality.hpp"
#include "tests/support/scratch_dir.hpp"
#include "world/octomap_file.hpp"

namespace lf::planner {
namespace {

namespace fs = std::filesystem;

// The example from docs/instance-format.md, without its map.
constexpr const char* kInstanceText = R"({
  "workspace": {"min": [0, 0, 0], "max": [6, 6, 2]},
  "obstacles": [{"type": "cylinder", "center": [1.5, 2.0], "radius": 0.2, "z": [0, 2]},
                {"type": "sphere", "center": [3, 3, 1], "radius": 0.3},
                {"type": "box", "min": [4, 0, 0], "max": [4.2, 2, 2]}],
  "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2,
  "comment": "unknown keys are ignored",
  "agents": [{"id": "cf01", "start": [0.5, 0.5, 1.0], "goal": [5.5, 5.5, 1.0]},
             {"id": "cf02", "start": [0.5, 1.5, 1.0], "goal": [5.5, 4.5, 1.0]}]
})";

// A fresh directory per test (test::ScratchDir) and the files written into it.
class TempDir {
 public:
  const fs::path& path() const { return scratch_.path(); }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = path() / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  test::ScratchDir scratch_;
};

// The message of the InstanceError that parsing `text` throws, or a test failure.
std::string instance_error(const std::string& text, const fs::path& base_dir = {}) {
  try {
    parse_instance(text, base_dir);
  } catch (const InstanceError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InstanceError for:\n" << text;
  return "";
}

// kInstanceText with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kInstanceText;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string with_map(const std::string& map_file) {
  return edited("\"agent_radius\"", "\"octomap\": \"" + map_file + "\", \"agent_radius\"");
}

void expect_equal(const Instance& a, const Instance& b) {
  EXPECT_EQ(a.workspace.min, b.workspace.min);
  EXPECT_EQ(a.workspace.max, b.workspace.max);
  EXPECT_EQ(a.agent_radius, b.agent_radius);
  EXPECT_EQ(a.target_radius, b.target_radius);
  EXPECT_EQ(a.travel_distance, b.travel_distance);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    ASSERT_EQ(a.obstacles[i].index(), b.obstacles[i].index()) << "obstacle " << i;
    if (const auto* s = std::get_if<SphereObstacle>(&a.obstacles[i])) {
      const auto& t = std::get<SphereObstacle>(b.obstacles[i]);
      EXPECT_EQ(s->center, t.center);
      EXPECT_EQ(s->radius, t.radius);
    } else if (const auto* c = std::get_if<CylinderObstacle>(&a.obstacles[i])) {
      const auto& d = std::get<CylinderObstacle>(b.obstacles[i]);
      EXPECT_EQ(c->center, d.center);
      EXPECT_EQ(c->radius, d.radius);
      EXPECT_EQ(c->z_min, d.z_min);
      EXPECT_EQ(c->z_max, d.z_max);
    } else {
      EXPECT_EQ(std::get<BoxObstacle>(a.obstacles[i]).min,
                std::get<BoxObstacle>(b.obstacles[i]).min);
      EXPECT_EQ(std::get<BoxObstacle>(a.obstacles[i]).max,
                std::get<BoxObstacle>(b.obstacles[i]).max);
    }
  }
  test::expect_same_agents_and_limits(a, b);
}

// A map with two occupied voxels, written in OctoMap's binary format.
fs::path write_small_map(const TempDir& dir, const std::string& name) {
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(1.05f, 1.05f, 0.55f), true);
  tree.updateNode(octomap::point3d(2.05f, 1.05f, 0.55f), true);
  tree.updateNode(octomap::point3d(3.05f, 3.05f, 0.55f), false);
  const fs::path file = dir.path() / name;
  fs::create_directories(file.parent_path());
  const bool written =
      file.extension() == ".bt" ? tree.writeBinary(file.string()) : tree.write(file.string());
  EXPECT_TRUE(written);
  return file;
}

bool occupied(const octomap::OcTree& tree, double x, double y, double z) {
  const octomap::OcTreeNode* node = tree.search(x, y, z);
  return node != nullptr && tree.isNodeOccupied(node);
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// ---- Parsing ----

TEST(InstanceJson, ParsesEveryField) {
  const Instance instance = parse_instance(kInstanceText);
  EXPECT_EQ(instance.workspace.max, Vec3(6, 6, 2));
  EXPECT_FALSE(instance.workspace.planar());
  EXPECT_DOUBLE_EQ(instance.agent_radius, 0.2);
  EXPECT_DOUBLE_EQ(instance.target_radius, 0.1);
  EXPECT_DOUBLE_EQ(instance.travel_distance, 0.2);
  ASSERT_EQ(instance.obstacles.size(), 3u);
  const auto& cylinder = std::get<CylinderObstacle>(instance.obstacles[0]);
  EXPECT_EQ(cylinder.center, Vec2(1.5, 2.0));
  EXPECT_DOUBLE_EQ(cylinder.z_max, 2);
  EXPECT_DOUBLE_EQ(std::get<SphereObstacle>(instance.obstacles[1]).radius, 0.3);
  EXPECT_EQ(std::get<BoxObstacle>(instance.obstacles[2]).max, Vec3(4.2, 2, 2));
  ASSERT_EQ(instance.agents.size(), 2u);
  EXPECT_EQ(instance.agents[1].id, "cf02");
  EXPECT_EQ(instance.agents[1].goal, Vec3(5.5, 4.5, 1.0));
  EXPECT_EQ(instance.octomap, nullptr);
}

TEST(InstanceJson, ObstaclesAreOptional) {
  std::string text = kInstanceText;
  const auto begin = text.find("\"obstacles\"");
  text.erase(begin, text.find("\"agent_radius\"") - begin);
  EXPECT_TRUE(parse_instance(text).obstacles.empty());
}

TEST(InstanceJson, RoundTripIsExact) {
  Instance instance = parse_instance(kInstanceText);
  instance.agents[0].start = Vec3(0.1 + 0.2, 1.0 / 3.0, 1e-7);  // numbers without short forms
  instance.workspace.min.z() = -0.0;
  const Instance again = parse_instance(instance_to_json(instance));
  expect_equal(instance, again);
}

// A mixed fleet's own bodies, speeds and per-kind limits are written only when set, and read back.
TEST(InstanceJson, MixedFleetRoundTrip) {
  Instance instance = parse_instance(kInstanceText);
  instance.agents[0].radius = 0.1;
  instance.agents[0].max_speed = 1.0 / 3.0;
  instance.agents[1].kind = RobotKind::ground;
  instance.agents[1].radius = 0.25;
  instance.agents[1].height = 1.4;
  instance.agents[1].goal.z() = instance.agents[1].start.z();
  instance.step_duration = 0.15;
  instance.max_acceleration = 2;
  instance.multirotor_max_acceleration = 2;  // the workspace's kind's entry is max_acceleration
  instance.ground_max_acceleration = 0.75;
  const std::string json = instance_to_json(instance);
  EXPECT_NE(json.find(R"("max_acceleration": {"multirotor": 2.0, "ground": 0.75})"),
            std::string::npos)
      << json;
  const Instance again = parse_instance(json);
  expect_equal(instance, again);
  EXPECT_EQ(again.body_of(1), (RobotBody{RobotKind::ground, 0.25, 1.4}));
  EXPECT_DOUBLE_EQ(again.step_of(0), 0.05);
  EXPECT_EQ(instance_to_json(again), json);
}

TEST(InstanceJson, ExamplesParseAndRoundTrip) {
  for (const char* name :
       {"arena16.json", "arena15.json", "planar8.json", "arena_map.json", "mixed_arena.json"}) {
    SCOPED_TRACE(name);
    const Instance instance = read_instance_file(fs::path(LF_SOURCE_DIR) / "examples" / name);
    EXPECT_FALSE(instance.agents.empty());
    InstanceWriteOptions options;
    if (instance.octomap) options.octomap_file = "maps/arena.bt";
    const std::string json = instance_to_json(instance, options);
    expect_equal(instance, parse_instance(json, fs::path(LF_SOURCE_DIR) / "examples"));
  }
}

TEST(InstanceJson, ExampleSizesMatchTheirDocumentation) {
  const fs::path examples = fs::path(LF_SOURCE_DIR) / "examples";
  const Instance arena = read_instance_file(examples / "arena16.json");
  EXPECT_EQ(arena.agents.size(), 16u);
  EXPECT_EQ(arena.obstacles.size(), 5u);
  // arena16 without cf16: the LF paper's real-robot fleet of 15 (bench/run_fleet_bench.sh, row l).
  const Instance arena15 = read_instance_file(examples / "arena15.json");
  ASSERT_EQ(arena15.agents.size(), 15u);
  EXPECT_EQ(arena15.obstacles.size(), 5u);
  for (std::size_t i = 0; i < arena15.agents.size(); ++i) {
    EXPECT_EQ(arena15.agents[i].id, arena.agents[i].id);
    EXPECT_EQ(arena15.agents[i].start, arena.agents[i].start) << arena15.agents[i].id;
  }
  const Instance planar = read_instance_file(examples / "planar8.json");
  EXPECT_EQ(planar.agents.size(), 8u);
  EXPECT_TRUE(planar.workspace.planar());
  for (const auto& agent : planar.agents) {
    EXPECT_EQ(agent.start.z(), 0) << agent.id;
    EXPECT_EQ(agent.goal.z(), 0) << agent.id;
  }
  EXPECT_NE(read_instance_file(examples / "arena_map.json").octomap, nullptr);
  const Instance mixed = read_instance_file(examples / "mixed_arena.json");
  ASSERT_EQ(mixed.agents.size(), 6u);
  EXPECT_TRUE(mixed.mixed());
  EXPECT_EQ(mixed.workspace.max, Vec3(8, 8, 3));
  EXPECT_EQ(mixed.body_of(4), (RobotBody{RobotKind::ground, 0.25, 0.4}));
  EXPECT_DOUBLE_EQ(mixed.step_of(2), 1.2 * 0.2);
}

TEST(InstanceJson, WritingAMapNeedsItsFileName) {
  Instance instance = parse_instance(kInstanceText);
  instance.octomap = std::make_shared<octomap::OcTree>(0.1);
  EXPECT_THROW(instance_to_json(instance), InstanceError);
  InstanceWriteOptions options;
  options.octomap_file = "maps/m.bt";
  EXPECT_NE(instance_to_json(instance, options).find("\"octomap\": \"maps/m.bt\""),
            std::string::npos);
}

// ---- Errors name the field ----

// A hold point (AgentTask::hold) is written only when set and read back as written.
TEST(InstanceJson, HoldPointsRoundTrip) {
  Instance instance = parse_instance(kInstanceText);
  EXPECT_FALSE(instance.agents[0].hold);
  EXPECT_EQ(instance_to_json(instance).find("hold"), std::string::npos);
  instance.agents[1].hold = true;
  const Instance again = parse_instance(instance_to_json(instance));
  EXPECT_FALSE(again.agents[0].hold);
  EXPECT_TRUE(again.agents[1].hold);
  EXPECT_EQ(
      instance_error(edited("\"goal\": [5.5, 5.5, 1.0]", "\"goal\": [5.5, 5.5, 1.0], \"hold\": 1")),
      "agents[0] (cf01).hold: expected true or false, got 1");
}

TEST(InstanceJsonErrors, MissingAgentRadius) {
  EXPECT_EQ(instance_error(edited("\"agent_radius\": 0.2,", "")),
            "agent_radius: missing required field");
}

TEST(InstanceJsonErrors, NanStringAndNullAreNotNumbers) {
  EXPECT_EQ(instance_error(edited("[0.5, 1.5, 1.0]", "[0.5, 1.5, \"nan\"]")),
            "agents[1] (cf02).start[2]: expected a finite number, got string \"nan\"");
  EXPECT_EQ(instance_error(edited("\"travel_distance\": 0.2", "\"travel_distance\": \"NaN\"")),
            "travel_distance: expected a finite number, got string \"NaN\"");
  EXPECT_EQ(instance_error(edited("[5.5, 5.5, 1.0]", "[5.5, null, 1.0]")),
            "agents[0] (cf01).goal[1]: expected a finite number, got null");
  EXPECT_EQ(instance_error(edited("\"radius\": 0.3", "\"radius\": true")),
            "obstacles[1].radius: expected a finite number, got true");
}

// An id with newlines (found by fuzzing) is shown escaped, so the error stays one line.
TEST(InstanceJsonErrors, AnIdWithNewlinesIsShownEscaped) {
  std::string text = edited("[0.5, 1.5, 1.0]", "[0.5, 1.5, \"nan\"]");
  text.replace(text.find("\"cf02\""), 6, R"("c\nf02")");
  EXPECT_EQ(instance_error(text),
            R"(agents[1] ("c\nf02").start[2]: expected a finite number, got string "nan")");
}

TEST(InstanceJsonErrors, NegativeOrZeroRadius) {
  EXPECT_EQ(instance_error(edited("\"agent_radius\": 0.2", "\"agent_radius\": -0.2")),
            "agent_radius: must be positive, got -0.2");
  EXPECT_EQ(instance_error(edited("\"target_radius\": 0.1", "\"target_radius\": 0")),
            "target_radius: must be positive, got 0");
  EXPECT_EQ(instance_error(edited("\"radius\": 0.3", "\"radius\": -0.3")),
            "obstacles[1].radius: must be positive, got -0.3");
}

TEST(InstanceJsonErrors, UnknownObstacleType) {
  EXPECT_EQ(instance_error(edited("\"sphere\"", "\"cone\"")),
            "obstacles[1].type: unknown obstacle type 'cone' (expected sphere, cylinder or box)");
  EXPECT_EQ(instance_error(edited("\"type\": \"box\", ", "")),
            "obstacles[2].type: missing required field");
}

TEST(InstanceJsonErrors, WrongArrayLength) {
  EXPECT_EQ(instance_error(edited("\"min\": [0, 0, 0]", "\"min\": [0, 0]")),
            "workspace.min: expected 3 numbers, got 2");
  EXPECT_EQ(instance_error(edited("[5.5, 4.5, 1.0]", "[5.5, 4.5, 1.0, 0]")),
            "agents[1] (cf02).goal: expected 3 numbers, got 4");
  EXPECT_EQ(instance_error(edited("\"center\": [1.5, 2.0]", "\"center\": [1.5, 2.0, 1]")),
            "obstacles[0].center: expected 2 numbers, got 3");
  EXPECT_EQ(instance_error(edited("\"start\": [0.5, 0.5, 1.0]", "\"start\": 0.5")),
            "agents[0] (cf01).start: expected an array, got 0.5");
}

TEST(InstanceJsonErrors, OrderingAndShape) {
  EXPECT_EQ(instance_error(edited("\"max\": [6, 6, 2]", "\"max\": [6, -1, 2]")),
            "workspace.max[1]: must not be less than workspace.min[1]");
  EXPECT_EQ(instance_error(edited("\"z\": [0, 2]", "\"z\": [2, 0]")),
            "obstacles[0].z[1]: must not be less than z[0]");
  EXPECT_EQ(instance_error(edited("{\"id\": \"cf02\", ", "{")),
            "agents[1].id: missing required field");
  EXPECT_EQ(instance_error(edited("\"cf01\"", "\"\"")),
            "agents[0].id: expected a non-empty string, got string \"\"");
  EXPECT_EQ(instance_error("[1, 2]"), "instance: expected an object, got an array");
  EXPECT_EQ(instance_error(edited("\"obstacles\": [", "\"obstacles\": [7, ")),
            "obstacles[0]: expected an object, got 7");
}

TEST(InstanceJsonErrors, MalformedJsonCarriesThePosition) {
  const std::string message =
      instance_error(edited("\"agent_radius\": 0.2,", "\"agent_radius\" 0.2,"));
  EXPECT_EQ(message.rfind("malformed JSON: ", 0), 0u) << message;
  EXPECT_NE(message.find("line 6"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(instance_error("").rfind("malformed JSON: ", 0), 0u);
  EXPECT_NE(instance_error(edited("0.2,", "1e999,")).find("1e999"), std::string::npos);
}

TEST(InstanceJsonErrors, FileErrorsNameTheFile) {
  const TempDir dir;
  const fs::path missing = dir.path() / "absent.json";
  try {
    read_instance_file(missing);
    FAIL() << "no error";
  } catch (const InstanceError& error) {
    EXPECT_EQ(std::string(error.what()), "cannot read '" + missing.string() + "' (no such file)");
  }
  const fs::path bad =
      dir.write("bad.json", edited("\"agent_radius\": 0.2", "\"agent_radius\": -1"));
  try {
    read_instance_file(bad);
    FAIL() << "no error";
  } catch (const InstanceError& error) {
    EXPECT_EQ(std::string(error.what()), bad.string() + ": agent_radius: must be positive, got -1");
  }
}

// ---- OctoMap files ----

TEST(InstanceOctomap, LoadsABinaryMapRelativeToTheInstanceFile) {
  const TempDir dir;
  write_small_map(dir, "maps/small.bt");
  const fs::path file = dir.write("instance.json", with_map("maps/small.bt"));
  const Instance instance = read_instance_file(file);
  ASSERT_NE(instance.octomap, nullptr);
  EXPECT_DOUBLE_EQ(instance.octomap->getResolution(), 0.1);
  EXPECT_TRUE(occupied(*instance.octomap, 1.05, 1.05, 0.55));
  EXPECT_TRUE(occupied(*instance.octomap, 2.05, 1.05, 0.55));
  EXPECT_FALSE(occupied(*instance.octomap, 3.05, 3.05, 0.55));
  EXPECT_EQ(instance.octomap->search(5.05, 5.05, 1.55), nullptr);  // unknown space
}

TEST(InstanceOctomap, LoadsAFullMapAndAnAbsolutePath) {
  const TempDir dir;
  const fs::path map = write_small_map(dir, "small.ot");
  const Instance instance = parse_instance(with_map(map.string()), "/nonexistent");
  ASSERT_NE(instance.octomap, nullptr);
  EXPECT_TRUE(occupied(*instance.octomap, 1.05, 1.05, 0.55));
  EXPECT_FALSE(occupied(*instance.octomap, 3.05, 3.05, 0.55));
}

TEST(InstanceOctomap, LoadsTheShippedArenaMap) {
  const auto map =
      world::read_octomap_file(fs::path(LF_SOURCE_DIR) / "examples/maps/arena.bt", "arena");
  EXPECT_DOUBLE_EQ(map->getResolution(), 0.1);
  EXPECT_TRUE(occupied(*map, 2.95, 1.05, 1.05));   // wall A
  EXPECT_FALSE(occupied(*map, 2.95, 3.05, 1.05));  // its doorway is not mapped at all
  EXPECT_TRUE(occupied(*map, 4.05, 1.95, 0.05));   // wall B
}

TEST(InstanceOctomap, UnreadableMapFile) {
  const TempDir dir;
  EXPECT_EQ(instance_error(with_map("maps/x.bt"), dir.path()),
            "octomap: cannot read 'maps/x.bt' (no such file)");
  fs::create_directories(dir.path() / "maps/dir.bt");
  EXPECT_EQ(instance_error(with_map("maps/dir.bt"), dir.path()),
            "octomap: cannot read 'maps/dir.bt' (it is a directory)");
  EXPECT_EQ(instance_error(with_map("maps/x.png"), dir.path()),
            "octomap: unsupported map file 'maps/x.png' (expected a .bt or .ot file)");
  EXPECT_EQ(instance_error(edited("\"agent_radius\"", "\"octomap\": 3, \"agent_radius\"")),
            "octomap: expected a non-empty string, got 3");
}

TEST(InstanceOctomap, FilesThatAreNotMaps) {
  const TempDir dir;
  dir.write("text.bt", "hello\n");
  EXPECT_EQ(instance_error(with_map("text.bt"), dir.path()),
            "octomap: 'text.bt' is not an OctoMap binary (.bt) file");
  const fs::path full = write_small_map(dir, "full.ot");
  fs::rename(full, dir.path() / "full_named.bt");
  EXPECT_EQ(instance_error(with_map("full_named.bt"), dir.path()),
            "octomap: 'full_named.bt' is not an OctoMap binary (.bt) file");
  octomap::ColorOcTree colour(0.1);
  colour.updateNode(octomap::point3d(1.05f, 1.05f, 0.55f), true);
  ASSERT_TRUE(colour.write((dir.path() / "colour.ot").string()));
  EXPECT_EQ(instance_error(with_map("colour.ot"), dir.path()),
            "octomap: 'colour.ot' holds a ColorOcTree, not an OcTree");
}

TEST(InstanceOctomap, TruncatedOrCorruptDataIsAnErrorNotACrash) {
  const TempDir dir;
  for (const char* name : {"small.bt", "small.ot"}) {
    SCOPED_TRACE(name);
    const fs::path map = write_small_map(dir, name);
    std::ifstream in(map, std::ios::binary);
    const std::string contents((std::istreambuf_iterator<char>(in)), {});
    dir.write("cut_" + std::string(name), contents.substr(0, contents.size() - 7));
    EXPECT_NE(instance_error(with_map("cut_" + std::string(name)), dir.path())
                  .find("cannot read 'cut_" + std::string(name) + "'"),
              std::string::npos);
    // Every node claiming children: OctoMap alone would recurse until the stack overflows.
    std::string corrupt =
        contents.substr(0, contents.find("data\n") + 5) + std::string(4096, '\xff');
    dir.write("bad_" + std::string(name), corrupt);
    EXPECT_NE(instance_error(with_map("bad_" + std::string(name)), dir.path()).find("corrupt"),
              std::string::npos);
  }
}

// ---- Solutions ----

PlanResult two_agent_result() {
  PlanResult result;
  result.status = PlanStatus::solved;
  result.paths = {{Vec3(0.5, 0.5, 1), Vec3(0.6, 0.5, 1), Vec3(0.7, 0.5, 1)},
                  {Vec3(0.5, 1.5, 1), Vec3(0.5, 1.5, 1), Vec3(0.5, 1.5, 1)}};
  result.time_to_first_ms = 1.5;
  result.elapsed_ms = 2.25;
  return result;
}

TEST(SolutionJson, SolvedRoundTrip) {
  const Instance instance = parse_instance(kInstanceText);
  const PlanResult result = two_agent_result();
  const std::string json = solution_to_json(instance, result);
  EXPECT_EQ(json.rfind("{\n  \"status\": \"solved\"", 0), 0u) << json;
  const Solution solution = parse_solution(json);
  EXPECT_TRUE(solution.solved);
  EXPECT_EQ(solution.agents, 2u);
  EXPECT_EQ(solution.time_to_first_ms, 1.5);
  EXPECT_EQ(solution.elapsed_ms, 2.25);
  EXPECT_EQ(solution.soc, 2);
  EXPECT_EQ(solution.makespan, 2);
  EXPECT_EQ(solution.ids, (std::vector<std::string>{"cf01", "cf02"}));
  EXPECT_EQ(solution.paths, result.paths);
}

TEST(SolutionJson, UnsolvedHasNoPathsAndNoCosts) {
  const Instance instance = parse_instance(kInstanceText);
  PlanResult result;
  result.status = PlanStatus::timeout;
  result.elapsed_ms = 1000;
  const Solution solution = parse_solution(solution_to_json(instance, result));
  EXPECT_FALSE(solution.solved);
  EXPECT_EQ(solution.agents, 2u);
  EXPECT_TRUE(solution.paths.empty());
  EXPECT_FALSE(solution.soc.has_value());
  EXPECT_FALSE(solution.makespan.has_value());
  EXPECT_FALSE(solution.time_to_first_ms.has_value());
  EXPECT_EQ(solution.elapsed_ms, 1000);
}

TEST(SolutionJson, SolvedResultNeedsOnePathPerAgent) {
  const Instance instance = parse_instance(kInstanceText);
  PlanResult result = two_agent_result();
  result.paths.pop_back();
  EXPECT_THROW(solution_to_json(instance, result), std::invalid_argument);
}

TEST(SolutionJson, ReaderErrorsNameTheField) {
  const auto error = [](const std::string& text) -> std::string {
    try {
      parse_solution(text);
    } catch (const SolutionError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error(R"({"status": "done", "agents": 0, "paths": []})"),
            "status: expected \"solved\" or \"unsolved\", got string \"done\"");
  EXPECT_EQ(error(R"({"status": "solved", "agents": 2, "paths": []})"),
            "paths: expected 2 entries (one per agent), got 0");
  EXPECT_EQ(error(R"({"status": "solved", "agents": 1,
                      "paths": [{"id": "a", "path": [[0, 0, 0], [1, "x", 0]]}]})"),
            "paths[0] (a).path[1][1]: expected a finite number, got string \"x\"");
  EXPECT_EQ(error(R"({"status": "unsolved", "agents": -1, "paths": []})"),
            "agents: expected a non-negative integer, got -1");
}

TEST(SolutionJson, FilesRoundTrip) {
  const TempDir dir;
  const Instance instance = parse_instance(kInstanceText);
  const fs::path file = dir.path() / "solution.json";
  write_text_file(file, solution_to_json(instance, two_agent_result()));
  EXPECT_EQ(read_solution_file(file).paths, two_agent_result().paths);
  EXPECT_THROW(read_solution_file(dir.path() / "none.json"), SolutionError);
  EXPECT_THROW(write_text_file(dir.path() / "no/such/dir/x.json", "{}"), std::runtime_error);
}

// ---- SVG ----

TEST(Svg, DrawsEveryPart) {
  const Instance instance = parse_instance(edited("\"cf02\"", "\"a<&>b\""));
  const std::string svg = render_svg(instance, two_agent_result().paths);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800.00\"", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "class=\"start\""), 2u);
  EXPECT_EQ(count(svg, "class=\"goal\""), 2u);
  EXPECT_EQ(count(svg, "class=\"obstacle\""), 3u);
  EXPECT_NE(svg.find(">cf01</text>"), std::string::npos);
  EXPECT_NE(svg.find(">a&lt;&amp;&gt;b</text>"), std::string::npos);
  // Top-down with y up: cf01 starts at x = 0.5, y = 0.5 of a 6 m square drawn 752 px wide.
  EXPECT_NE(svg.find("<circle cx=\"86.67\" cy=\"713.33\" r=\"25.07\""), std::string::npos) << svg;
}

// Each robot at its own radius; ground robots as squares, with a legend line for the two shapes.
TEST(Svg, DrawsAMixedFleetsBodiesAtTheirSize) {
  const Instance instance =
      read_instance_file(fs::path(LF_SOURCE_DIR) / "examples" / "mixed_arena.json");
  const std::string svg = render_svg(instance);
  EXPECT_EQ(count(svg, "class=\"start\""), 4u);
  EXPECT_EQ(count(svg, "class=\"start ground\""), 2u);
  EXPECT_EQ(count(svg, "class=\"legend\""), 1u);
  // 752 px for 8 m: the small multirotor sm1 (r 0.1) at x = 1, y = 4; ground robot ug1's square.
  EXPECT_NE(svg.find("<circle cx=\"118.00\" cy=\"400.00\" r=\"9.40\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("<rect x=\"94.50\" y=\"141.50\" width=\"47.00\" height=\"47.00\""),
            std::string::npos)
      << svg;
  EXPECT_EQ(count(render_svg(parse_instance(kInstanceText)), "legend\">"), 0u);  // one kind
}

TEST(Svg, DrawsOccupiedMapLeavesOnceEach) {
  const TempDir dir;
  write_small_map(dir, "small.bt");
  Instance instance = parse_instance(with_map("small.bt"), dir.path());
  const std::string svg = render_svg(instance);
  const auto group = svg.find("<g class=\"octomap\">");
  ASSERT_NE(group, std::string::npos);
  EXPECT_EQ(count(svg.substr(group, svg.find("</g>", group) - group), "<rect"), 2u);
  EXPECT_EQ(count(svg, "<polyline"), 0u);
}

}  // namespace
}  // namespace lf::planner

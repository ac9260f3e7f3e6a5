// The lf-plan tool end to end: runs the real binary on temp files and checks exit codes, the
// single stderr line naming the field or agent, and the solution it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "planner/io/instance_json.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/scratch_dir.hpp"

namespace lf::planner {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::CliRun;
using test::read_file;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// Two agents crossing a 4 x 4 x 2 m room; each test edits what it needs.
json base_instance() {
  return json::parse(R"({
    "workspace": {"min": [0, 0, 0], "max": [4, 4, 2]},
    "obstacles": [],
    "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2,
    "agents": [{"id": "cf01", "start": [0.5, 0.5, 1.0], "goal": [3.5, 3.5, 1.0]},
               {"id": "cf02", "start": [3.5, 0.5, 1.0], "goal": [0.5, 3.5, 1.0]}]
  })");
}

class LfPlanCli : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  fs::path write_instance(const json& instance) const {
    return write("instance.json", instance.dump(2));
  }

  CliRun run_lf_plan(const std::vector<std::string>& arguments) const {
    return test::run_cli(LF_PLAN_BINARY, arguments, dir_);
  }

  // Runs lf-plan on `instance` and expects the bad-input contract: exit 2, nothing on stdout,
  // exactly one stderr line "lf-plan: ..." containing every one of `expected`.
  void expect_rejected(const json& instance, const std::vector<std::string>& expected) const {
    expect_rejected_file(write_instance(instance), expected);
  }
  void expect_rejected_file(const fs::path& file, const std::vector<std::string>& expected) const {
    const CliRun result = run_lf_plan({file.string(), "--time-limit-ms", "20000"});
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_EQ(result.out, "");
    const auto lines = lines_of(result.err);
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0].rfind("lf-plan: ", 0), 0u) << lines[0];
    for (const auto& part : expected) EXPECT_NE(lines[0].find(part), std::string::npos) << lines[0];
  }

  const fs::path& dir() const { return dir_; }

 private:
  test::ScratchDir scratch_;
  const fs::path dir_ = scratch_.path();
};

json box(std::vector<double> min, std::vector<double> max) {
  return {{"type", "box"}, {"min", min}, {"max", max}};
}

// ---- Bad input: exit 2 and one line naming the field or agent ----

TEST_F(LfPlanCli, UnreadableFile) {
  expect_rejected_file(dir() / "absent.json", {"absent.json", "cannot read", "no such file"});
}

TEST_F(LfPlanCli, MalformedJson) {
  expect_rejected_file(write("instance.json", "{\"workspace\": {\"min\": [0, 0, 0],,}"),
                       {"instance.json", "malformed JSON", "line 1"});
}

TEST_F(LfPlanCli, MissingNumber) {
  json instance = base_instance();
  instance.erase("agent_radius");
  expect_rejected(instance, {"agent_radius: missing required field"});
}

TEST_F(LfPlanCli, NegativeNumber) {
  json instance = base_instance();
  instance["travel_distance"] = -0.2;
  expect_rejected(instance, {"travel_distance: must be positive"});
}

TEST_F(LfPlanCli, NanString) {
  json instance = base_instance();
  instance["agents"][1]["start"][0] = "nan";
  expect_rejected(instance, {"agents[1] (cf02).start[0]: expected a finite number"});
}

TEST_F(LfPlanCli, UnknownObstacleType) {
  json instance = base_instance();
  instance["obstacles"].push_back({{"type", "cone"}, {"center", {1, 1, 1}}});
  expect_rejected(instance, {"obstacles[0].type: unknown obstacle type 'cone'"});
}

TEST_F(LfPlanCli, StartInsideAnObstacle) {
  json instance = base_instance();
  instance["obstacles"].push_back(
      {{"type", "sphere"}, {"center", {3.5, 0.6, 1.0}}, {"radius", 0.3}});
  expect_rejected(instance, {"cf02", "start"});
}

TEST_F(LfPlanCli, GoalOutsideTheWorkspace) {
  json instance = base_instance();
  instance["agents"][0]["goal"] = {3.5, 4.5, 1.0};
  expect_rejected(instance, {"cf01", "goal"});
  instance["agents"][0]["goal"] = {3.5, 3.5, 1.9};  // inside W, but the sphere of radius r is not
  expect_rejected(instance, {"cf01", "goal"});
}

TEST_F(LfPlanCli, TwoStartsCloserThanTwoRadii) {
  json instance = base_instance();
  instance["agents"][1]["start"] = {0.85, 0.5, 1.0};
  expect_rejected(instance, {"cf01", "cf02", "start"});
}

TEST_F(LfPlanCli, TwoGoalsCloserThanTwoRadii) {
  json instance = base_instance();
  instance["agents"][1]["goal"] = {3.5, 3.15, 1.0};
  expect_rejected(instance, {"cf01", "cf02", "goal"});
}

// cf02's goal lies in the corner x, y > 3 behind two full-height walls: no path exists. The
// planner must say so (PlanStatus::invalid naming the agent) instead of searching until timeout.
TEST_F(LfPlanCli, GoalThatCannotBeReached) {
  json instance = base_instance();
  instance["agents"][0]["goal"] = {0.5, 3.5, 1.0};
  instance["agents"][1]["goal"] = {3.5, 3.5, 1.0};
  instance["obstacles"].push_back(box({2.9, 2.9, 0}, {3.0, 4, 2}));
  instance["obstacles"].push_back(box({2.9, 2.9, 0}, {4, 3.0, 2}));
  expect_rejected(instance, {"cf02"});
}

// ---- Usage errors: exit 2, the problem, then where the usage is ----

void expect_usage_error(const CliRun& result, const std::string& problem) {
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.out, "");
  const auto lines = lines_of(result.err);
  ASSERT_EQ(lines.size(), 2u) << result.err;
  EXPECT_EQ(lines[0].rfind("lf-plan: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(problem), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1], "lf-plan: see 'lf-plan --help' for the usage");
}

TEST_F(LfPlanCli, BadFlags) {
  const std::string file = write_instance(base_instance()).string();
  expect_usage_error(run_lf_plan({file, "--frobnicate"}), "unknown flag '--frobnicate'");
  expect_usage_error(run_lf_plan({file, "--time-limit-ms", "-5"}), "--time-limit-ms");
  expect_usage_error(run_lf_plan({file, "--time-limit-ms", "fast"}), "--time-limit-ms");
  expect_usage_error(run_lf_plan({file, "--time-limit-ms=12ms"}), "--time-limit-ms");
  expect_usage_error(run_lf_plan({file, "--seed", "-1"}), "--seed");
  expect_usage_error(run_lf_plan({file, "-o"}), "-o: needs a value");
  expect_usage_error(run_lf_plan({}), "no instance file");
  expect_usage_error(run_lf_plan({file, file}), "more than one instance file");
}

TEST_F(LfPlanCli, HelpPrintsUsage) {
  const CliRun result = run_lf_plan({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out.rfind("usage: lf-plan", 0), 0u);
}

TEST_F(LfPlanCli, UnwritableOutputIsOneLine) {
  const std::string file = write_instance(base_instance()).string();
  const CliRun result = run_lf_plan({file, "-o", (dir() / "no/such/dir/out.json").string()});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  const auto lines = lines_of(result.err);
  ASSERT_EQ(lines.size(), 1u) << result.err;
  EXPECT_NE(lines[0].find("cannot write"), std::string::npos) << lines[0];
}

// ---- Solving (needs the real planner) ----

void expect_solution_of(const Instance& instance, const Solution& solution) {
  EXPECT_TRUE(solution.solved);
  EXPECT_EQ(solution.agents, instance.agents.size());
  ASSERT_EQ(solution.paths.size(), instance.agents.size());
  for (std::size_t i = 0; i < instance.agents.size(); ++i) {
    const AgentTask& agent = instance.agents[i];
    EXPECT_EQ(solution.ids[i], agent.id);
    ASSERT_FALSE(solution.paths[i].empty()) << agent.id;
    EXPECT_LE((solution.paths[i].front() - agent.start).norm(), 1e-9) << agent.id;
    EXPECT_LE((solution.paths[i].back() - agent.goal).norm(), instance.target_radius + 1e-9)
        << agent.id;
  }
  ASSERT_TRUE(solution.soc.has_value());
  EXPECT_GE(*solution.soc, 0);
}

TEST_F(LfPlanCli, SolvesASmallInstanceToStdout) {
  const fs::path file = write_instance(base_instance());
  const CliRun result = run_lf_plan({file.string(), "--time-limit-ms", "20000", "--seed", "7"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  expect_solution_of(read_instance_file(file), parse_solution(result.out));
}

// A problem as lf-server records it: a robot drifted to 0.3 m of another (2r = 0.4) and a
// person walked up to 0.1 m of a robot's clearance. Plain planning refuses it; --replan repairs
// the start, cuts the person for that robot and solves, as the server's loop does.
TEST_F(LfPlanCli, ReplanPlansARecordedProblemAsTheServerDoes) {
  json instance = base_instance();
  instance["agents"][1]["start"] = {0.8, 0.5, 1.0};
  instance["moving_obstacles"] = json::parse(R"([{"id": "person", "type": "cylinder",
    "center": [2.0, 2.0], "radius": 0.25, "z": [0, 1.8], "velocity": [0.0, -0.5, 0.0]}])");
  instance["agents"].push_back(
      {{"id", "cf03"}, {"start", {2.0, 2.55, 1.0}}, {"goal", {2.0, 3.5, 1.0}}});
  const fs::path file = write_instance(instance);
  const CliRun plain = run_lf_plan({file.string()});
  EXPECT_EQ(plain.exit_code, 2) << plain.err;
  const CliRun replanned =
      run_lf_plan({file.string(), "--replan", "--time-limit-ms", "2000", "--seed", "3"});
  ASSERT_EQ(replanned.exit_code, 0) << replanned.err;
  const Solution solution = parse_solution(replanned.out);
  ASSERT_TRUE(solution.solved);
  ASSERT_EQ(solution.paths.size(), 3u);
  EXPECT_GE((solution.paths[0].front() - solution.paths[1].front()).norm(), 0.4 - 1e-9);
  EXPECT_LE((solution.paths[1].back() - Vec3(0.5, 3.5, 1.0)).norm(), 0.1);
  const CliRun flag_value = run_lf_plan({file.string(), "--replan=yes"});
  EXPECT_EQ(flag_value.exit_code, 2);
  EXPECT_NE(flag_value.err.find("--replan: takes no value"), std::string::npos) << flag_value.err;
}

TEST_F(LfPlanCli, WritesFilesAndSummary) {
  const fs::path file = write_instance(base_instance());
  const fs::path out = dir() / "solution.json", svg = dir() / "plan.svg";
  const CliRun result =
      run_lf_plan({file.string(), "-o", out.string(), "--svg", svg.string(), "--summary"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_solution_of(read_instance_file(file), read_solution_file(out));
  // The table goes to stdout, the JSON only to -o.
  EXPECT_EQ(result.out.find('{'), std::string::npos) << result.out;
  for (const char* row : {"agents", "status", "soc/lb", "makespan", "HL nodes"}) {
    EXPECT_NE(result.out.find(row), std::string::npos) << row;
  }
  const std::string drawing = read_file(svg);
  EXPECT_EQ(drawing.rfind("<svg", 0), 0u);
  EXPECT_NE(drawing.find("<polyline"), std::string::npos);
}

TEST_F(LfPlanCli, ShippedExamplesAreValidAndSolve) {
  for (const char* name : {"arena16.json", "arena15.json", "planar8.json", "arena_map.json"}) {
    SCOPED_TRACE(name);
    const fs::path file = fs::path(LF_SOURCE_DIR) / "examples" / name;
    const fs::path out = dir() / "solution.json";
    const CliRun result =
        run_lf_plan({file.string(), "--time-limit-ms", "60000", "-o", out.string()});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.err, "");
    expect_solution_of(read_instance_file(file), read_solution_file(out));
  }
}

}  // namespace
}  // namespace lf::planner

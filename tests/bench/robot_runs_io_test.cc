// The robot-runs cache file: written and read back whole (runs, tasks, the control run's
// moving_unaided_s); current caches load, stale ones are ignored, damaged ones throw an
// InputError naming the file (the executor then warns and re-runs).
#include "bench/robot_runs_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenes/scene_io.h"

namespace supportbench {
namespace {

using ::testing::HasSubstr;

// A cache of one run, a control run and two tasks, as the executor writes it.
RobotRunsFile File(const std::string& commit, const RobotRun& run) {
  RobotRunsFile file;
  file.commit = commit;
  file.scene_hash = "h";
  file.runs["lift:B:A|naive"] = run;
  RobotRun control;
  control.outcome = RobotOutcome::kClean;
  control.moved_at_s = {{"C", 2.5}};
  file.runs[kControlRunKey] = control;
  file.tasks.push_back({"lift:B:A", "top-down", true, true, std::nullopt, "", ""});
  file.tasks.push_back({"push:C:A:+x", "push", false, false, RobotOutcome::kUnreachable,
                        "no IK for the approach", ""});
  return file;
}
std::string Cache(const std::string& commit, const RobotRun& run) {
  return RobotRunsToJson(File(commit, run));
}

TEST(RobotRunsIo, CurrentCacheRoundTrips) {
  RobotRun run;
  run.outcome = RobotOutcome::kSupportFall;
  run.safe = true;
  run.peak_filtered_force_N = 0.7;
  run.objects_fallen = 2;
  run.collateral = {"C"};
  run.wall_s = 1.5;
  run.securing_disturbance_m = 0.004;
  run.extraction = "slid 0.030 m toward -x, then raised straight up (T out from under the held S)";
  const auto file = ParseRobotRuns(Cache("c1", run), "r.json", "c1", "h");
  ASSERT_TRUE(file.has_value());
  EXPECT_EQ(file->commit, "c1");
  EXPECT_EQ(file->scene_hash, "h");
  ASSERT_EQ(file->runs.size(), 2u);
  const RobotRun& back = file->runs.at("lift:B:A|naive");
  EXPECT_EQ(back.outcome, RobotOutcome::kSupportFall);
  EXPECT_TRUE(back.safe);
  EXPECT_EQ(back.peak_filtered_force_N, 0.7);
  EXPECT_EQ(back.objects_fallen, 2);
  EXPECT_EQ(back.collateral, std::vector<std::string>{"C"});
  EXPECT_EQ(back.wall_s, 1.5);
  EXPECT_EQ(back.securing_disturbance_m, 0.004);
  EXPECT_EQ(back.extraction, run.extraction);
  // The task list and the control run come back too, and the text is the writer's again.
  ASSERT_EQ(file->tasks.size(), 2u);
  EXPECT_TRUE(file->tasks[0].kept && file->tasks[0].hazard);
  EXPECT_FALSE(file->tasks[1].kept);
  EXPECT_EQ(file->tasks[1].one_hand_outcome, RobotOutcome::kUnreachable);
  EXPECT_EQ(file->tasks[1].message, "no IK for the approach");
  EXPECT_EQ(file->runs.at(kControlRunKey).moved_at_s.at("C"), 2.5);
  EXPECT_EQ(RobotRunsToJson(*file), Cache("c1", run));
}

// The file's layout, key by key, as readers outside C++ (python/supportbench/sets.py) see it.
TEST(RobotRunsIo, WritesTheDocumentedLayout) {
  const nlohmann::json j = nlohmann::json::parse(Cache("c1", RobotRun{}));
  EXPECT_EQ(j.at("format"), "supportbench.robot_runs");
  EXPECT_EQ(j.at("version"), kRobotRunsVersion);
  EXPECT_EQ(j.at("moving_unaided_s"), nlohmann::json({{"C", 2.5}}));
  EXPECT_EQ(j.at("tasks").at(0),
            nlohmann::json(
                {{"key", "lift:B:A"}, {"kind", "top-down"}, {"kept", true}, {"hazard", true}}));
  EXPECT_EQ(j.at("tasks").at(1), nlohmann::json({{"key", "push:C:A:+x"},
                                                 {"kind", "push"},
                                                 {"kept", false},
                                                 {"one_hand_outcome", "unreachable"},
                                                 {"message", "no IK for the approach"}}));
  EXPECT_EQ(SceneFileHash("abc"), std::to_string(RobotRunsHash("abc")));
  // The hash is pinned: caches and seedless scenes' task lists depend on it.
  EXPECT_EQ(RobotRunsHash(""), 1469598103934665603ull);
  EXPECT_EQ(RobotRunsHash("scene"), 16943531268580656161ull);
}

TEST(RobotRunsIo, StaleCacheIsIgnoredQuietly) {
  EXPECT_FALSE(ParseRobotRuns(Cache("old", RobotRun{}), "r.json", "new", "h").has_value());
  EXPECT_FALSE(ParseRobotRuns(Cache("c1", RobotRun{}), "r.json", "c1", "other").has_value());
  // A cache of the older run format (version 1) is replaced, not an error.
  EXPECT_FALSE(ParseRobotRuns(R"({"format": "supportbench.robot_runs", "version": 1, "runs": {}})",
                              "r.json", "c1", "h")
                   .has_value());
}

TEST(RobotRunsIo, DamagedCacheThrowsNamingTheFile) {
  for (const std::string& text :
       {std::string("garbage{{"), std::string("[1, 2]"), std::string(R"({"format": 5})"),
        std::string(
            R"({"format": "supportbench.robot_runs", "version": VERSION, "runs": {"k": 3}})"),
        // Runs without tasks, a task without "kept", a moving_unaided_s the control run lacks.
        std::string(R"({"format": "supportbench.robot_runs", "version": VERSION, "runs": {}})"),
        std::string(R"({"format": "supportbench.robot_runs", "version": VERSION, "runs": {},
          "tasks": [{"key": "k", "kind": "lift"}], "moving_unaided_s": {}})"),
        std::string(R"({"format": "supportbench.robot_runs", "version": VERSION, "runs": {},
          "tasks": [], "moving_unaided_s": {"A": 1.0}})"),
        std::string(R"({"format": "supportbench.robot_runs", "version": VERSION, "runs": {"k":
          {"outcome": "clean", "message": "", "safe": false, "fall_detected": false,
           "peak_filtered_force_N": 0, "secured_moved": false, "objects_fallen": 1e300,
           "falls_caught": 0, "collateral": []}}})"),
        std::string(R"({"format": "supportbench.robot_runs", "version": VERSION, "runs": {"k":
          {"outcome": "exploded", "message": "", "safe": false, "fall_detected": false,
           "peak_filtered_force_N": 0, "secured_moved": false, "objects_fallen": 0,
           "falls_caught": 0, "collateral": []}}})"),
        R"({"format": "supportbench.robot_runs", "version": VERSION, "name": ")" +
            std::string(100000, 'x')}) {
    // The current version, so that only the damage is wrong.
    std::string current = text;
    if (const auto at = current.find("VERSION"); at != std::string::npos) {
      current.replace(at, 7, std::to_string(kRobotRunsVersion));
    }
    SCOPED_TRACE(current.substr(0, 80));
    try {
      ParseRobotRuns(current, "scene/robot_runs.json", "c1", "h");
      ADD_FAILURE() << "no exception";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("scene/robot_runs.json: "));
      EXPECT_LT(std::string(e.what()).size(), 400u);
    }
  }
}

// Decisions are named only in the cache: the keys existing caches hold ("TASK|naive",
// "TASK|safe:<id>"), "refused" in messages; an Algorithm 1 decision names its object by id.
TEST(RobotRunsIo, DecisionsAreNamedAsTheCacheKeysThem) {
  Scene scene;
  for (const char* id : {"table", "A", "B"}) {
    Object o;
    o.id = id;
    scene.objects.push_back(o);
  }
  EXPECT_EQ(RunKey("lift:B:A", RobotDecision::OneHand(), scene), "lift:B:A|naive");
  EXPECT_EQ(RunKey("lift:B:A", RobotDecision::Algorithm1(1), scene), "lift:B:A|safe:A");
  EXPECT_EQ(RunKey("push:B:A:+x", RobotDecision::Algorithm1(2), scene), "push:B:A:+x|safe:B");
  EXPECT_EQ(RobotDecisionName(RobotDecision::Refused(), scene), "refused");
  // A perceived Algorithm 1 decision is another execution: its own key.
  EXPECT_EQ(RunKey("lift:B:A", RobotDecision::Algorithm1(1, true), scene),
            "lift:B:A|safe:A@perceived");
  EXPECT_NE(RobotDecision::Algorithm1(1, true), RobotDecision::Algorithm1(1));
  EXPECT_NE(RobotDecision::Algorithm1(1), RobotDecision::Algorithm1(2));
  EXPECT_EQ(RobotDecision{}, RobotDecision::OneHand());
  try {
    RobotDecisionName(RobotDecision::Algorithm1(3), scene);
    ADD_FAILURE() << "no throw for a secured index outside the scene";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("secured index must be within a scene of 3 objects, got 3"));
  }
}

}  // namespace
}  // namespace supportbench

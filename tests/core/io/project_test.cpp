#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "flexteach/io/project.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

std::string paperJson() {
  std::ifstream in(std::string(FLEXTEACH_SOURCE_DIR) + "/resources/examples/paper-belt.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Project, PaperExampleLoadsWithDesignValues) {
  auto p = parseProject(paperJson());
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(p->kind, ProjectKind::kBelt);
  EXPECT_DOUBLE_EQ(p->belt.drive.Kp, 15.0);
  EXPECT_DOUBLE_EQ(p->belt.drive.Kv, 0.0023);
  EXPECT_DOUBLE_EQ(p->belt.drive.K_L, 51.3);
  EXPECT_DOUBLE_EQ(p->belt.drive.D_L, 5.2355e-4);
  EXPECT_DOUBLE_EQ(p->belt.drive.J_M, 1.5e-5);
  EXPECT_DOUBLE_EQ(p->belt.drive.J_L, 2.0e-5);
  EXPECT_DOUBLE_EQ(p->belt.motion.distance, 6.28);
  EXPECT_DOUBLE_EQ(p->belt.motion.T, 0.00025);
  EXPECT_DOUBLE_EQ(p->belt.compensation.gamma, 130.0);
}

TEST(Project, DefaultProjectIsTheEmbeddedPaperCase) {
  const Project p = defaultProject();
  auto fromFile = parseProject(paperJson());
  ASSERT_TRUE(fromFile);
  EXPECT_EQ(serializeProject(p), serializeProject(*fromFile));
  EXPECT_EQ(p.name, fromFile->name);
}

TEST(Project, RoundTripIsCanonical) {
  Project p = defaultProject();
  p.belt.motion.moves = {{1.0, 10.0, {}, 0.1}, {-2.0, {}, 100.0, 0.0}};
  p.belt.motion.motor_limits.torque = 1.5;
  const std::string text = serializeProject(p);
  auto back = parseProject(text);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(serializeProject(*back), text);
  EXPECT_EQ(projectHash(*back), projectHash(p));
  ASSERT_EQ(back->belt.motion.moves.size(), 2u);
  EXPECT_EQ(*back->belt.motion.moves[0].v_max, 10.0);
  EXPECT_FALSE(back->belt.motion.moves[0].a_max.has_value());
}

TEST(Project, MissingOptionalKeysTakeDefaults) {
  auto p = parseProject(R"({"format":"flexteach-project","version":1,"kind":"belt",
                            "drive":{"J_L":3e-5}})");
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_DOUBLE_EQ(p->belt.drive.J_L, 3e-5);
  EXPECT_DOUBLE_EQ(p->belt.drive.Kp, 15.0);
  EXPECT_DOUBLE_EQ(p->belt.motion.v_max, 24.0);
  EXPECT_EQ(p->belt.compensation.method, compensation::Method::kExact);
}

struct BadCase {
  const char* json;
  ErrorCode code;
  const char* message_part;
};

class ProjectBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(ProjectBad, GivesClearError) {
  const BadCase& c = GetParam();
  auto p = parseProject(c.json);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code, c.code) << p.error().message;
  EXPECT_NE(p.error().message.find(c.message_part), std::string::npos) << p.error().message;
}

#define HDR R"("format":"flexteach-project","version":1,"kind":"belt")"
INSTANTIATE_TEST_SUITE_P(
    Cases, ProjectBad,
    ::testing::Values(
        BadCase{"{" HDR R"(,"drive":{"J_L":-1e-05}})", ErrorCode::kInvalidArgument,
                "drive.J_L must be > 0 kg·m², got -1e-05"},
        BadCase{"{" HDR R"(,"drive":{"K_L":0}})", ErrorCode::kInvalidArgument,
                "drive.K_L must be > 0 N·m/rad, got 0"},
        BadCase{"{" HDR R"(,"drive":{"D_L":-1}})", ErrorCode::kInvalidArgument, "drive.D_L"},
        BadCase{"{" HDR R"(,"drive":{"Kp":1e999}})", ErrorCode::kParse, "number overflow"},
        BadCase{"{" HDR R"(,"drive":{"Kp":NaN}})", ErrorCode::kParse, "malformed JSON"},
        BadCase{"{" HDR R"(,"drive":{"J_l":1}})", ErrorCode::kParse, "unknown key drive.J_l"},
        BadCase{"{" HDR R"(,"motor":{}})", ErrorCode::kParse, "unknown key motor"},
        BadCase{"{" HDR R"(,"drive":{"Kp":"15"}})", ErrorCode::kParse, "drive.Kp must be a number"},
        BadCase{"{" HDR R"(,"motion":{"T":0}})", ErrorCode::kInvalidArgument, "motion.T"},
        BadCase{"{" HDR R"(,"motion":{"profile":"fast"}})", ErrorCode::kInvalidArgument,
                "motion.profile"},
        BadCase{"{" HDR R"(,"motion":{"moves":[{"distance":1,"dwel":0}]}})", ErrorCode::kParse,
                "unknown key motion.moves[0].dwel"},
        BadCase{"{" HDR R"(,"motion":{"moves":[{"v_max":1}]}})", ErrorCode::kParse,
                "motion.moves[0].distance is required"},
        BadCase{"{" HDR R"(,"compensation":{"gamma":-130}})", ErrorCode::kInvalidArgument,
                "compensation.gamma must be > 0 rad/s, got -130"},
        BadCase{"{" HDR R"(,"compensation":{"method":"magic"}})", ErrorCode::kInvalidArgument,
                "compensation.method"},
        BadCase{R"({"format":"flexteach-project","version":2})", ErrorCode::kVersion, "newer"},
        BadCase{R"({"format":"something"})", ErrorCode::kParse, "not a project file"},
        BadCase{R"({"format":"flexteach-project","version":1,"kind":"gear"})", ErrorCode::kParse,
                "kind must be"},
        BadCase{R"({"format":"flexteach-project","version":1,"dri)", ErrorCode::kParse,
                "malformed JSON"},
        BadCase{"[1,2]", ErrorCode::kParse, "must be a JSON object"}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) {
      return std::to_string(param_info.index);
    });

TEST(Project, SaveIsAtomicAndLoadable) {
  const test::TempDir tmp;
  const auto& dir = tmp.path();
  const auto path = dir / "p.json";
  Project p = defaultProject();
  p.name = "saved";
  ASSERT_TRUE(saveProject(p, path));
  EXPECT_FALSE(std::filesystem::exists(dir / "p.json.tmp"));
  auto back = loadProject(path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->name, "saved");
  auto missing = loadProject(dir / "missing.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace flexteach::io

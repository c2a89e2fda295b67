#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "flexteach/io/project.hpp"
#include "support/temp_dir.hpp"

namespace flexteach::io {
namespace {

std::string exampleJson(const std::string& name) {
  std::ifstream in(std::string(FLEXTEACH_SOURCE_DIR) + "/resources/examples/" + name);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A minimal multi project: a belt axis with `belt` spliced into its object, and an arm axis.
std::string multi(const std::string& belt_extra, const std::string& top_extra = "") {
  return R"({"format":"flexteach-project","version":1,"kind":"multi","name":"m",)" + top_extra +
         R"("axes":[{"name":"a","kind":"arm"},{"name":"b","kind":"belt")" + belt_extra + "}]}";
}

std::string multiErrorOf(const std::string& json) {
  auto p = parseProject(json);
  return p ? std::string("(parsed)") : p.error().message;
}

TEST(ProjectMulti, TheTwoAxisExampleLoads) {
  auto p = parseProject(exampleJson("two-axis.json"));
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(p->kind, ProjectKind::kMulti);
  ASSERT_EQ(p->multi.axes.size(), 2u);
  EXPECT_EQ(p->multi.axes[0].name, "base");
  EXPECT_EQ(p->multi.axes[1].kind, AxisKind::kBelt);
  EXPECT_DOUBLE_EQ(p->multi.axes[0].belt.drive.K_L, 51.3);
  ASSERT_TRUE(p->multi.axes[1].load_inertia_table);
  EXPECT_EQ(p->multi.axes[1].load_inertia_table->J_L.size(), 5u);
  EXPECT_FALSE(p->multi.axes[0].load_inertia_table);
}

TEST(ProjectMulti, SerialisationRoundTripsAndTheHashFollowsTheContent) {
  auto p = parseProject(multi(R"(,"drive":{"K_L":2.5},"load_inertia_table":
      {"position":[0,1,2.5],"J_L":[1e-5,0.1,3e-5]})"));
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(p->multi.axes[0].kind, AxisKind::kArm);
  const std::string text = serializeProject(*p);
  auto again = parseProject(text);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(serializeProject(*again), text);
  EXPECT_EQ(projectHash(*again), projectHash(*p));
  EXPECT_EQ(again->multi.axes[1].load_inertia_table->J_L[1], 0.1);
  EXPECT_EQ(again->multi.axes[1].belt.drive.K_L, 2.5);
  Project changed = *again;
  changed.multi.axes[1].load_inertia_table->J_L[2] = 3.0000001e-5;
  EXPECT_NE(projectHash(changed), projectHash(*p));
  changed = *again;
  changed.multi.axes[1].name = "c";
  EXPECT_NE(projectHash(changed), projectHash(*p));

  flexteach::test::TempDir dir;
  ASSERT_TRUE(saveProject(*p, dir / "m.json"));
  auto loaded = loadProject(dir / "m.json");
  ASSERT_TRUE(loaded);
  EXPECT_EQ(serializeProject(*loaded), text);
}

TEST(ProjectMulti, SingleAxisProjectsOfVersionOneStillRead) {
  auto p = parseProject(exampleJson("paper-belt.json"));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, ProjectKind::kBelt);
  EXPECT_NE(serializeProject(*p).find("\"version\": 1"), std::string::npos);
}

TEST(ProjectMulti, ErrorsNameTheJsonPath) {
  EXPECT_EQ(multiErrorOf(multi(R"(,"drive":{"K_L":-1})")),
            "axes[1].drive.K_L must be > 0 N·m/rad, got -1");
  EXPECT_EQ(multiErrorOf(multi(R"(,"motion":{"v_max":0})")),
            "axes[1].motion.v_max must be > 0 rad/s, got 0");
  EXPECT_NE(multiErrorOf(multi(R"(,"drive":{"Kx":1})")).find("unknown key axes[1].drive.Kx"),
            std::string::npos);
  EXPECT_NE(multiErrorOf(multi(R"(,"speed":1)")).find("unknown key axes[1].speed"),
            std::string::npos);
  EXPECT_NE(multiErrorOf(multi(R"(,"tip_motion":{})")).find("unknown key axes[1].tip_motion"),
            std::string::npos);  // an arm section on a belt axis
  EXPECT_NE(
      multiErrorOf(multi(R"(,"drive":{"K_L":"stiff"})")).find("axes[1].drive.K_L must be a number"),
      std::string::npos);
  EXPECT_NE(multiErrorOf(multi(R"(,"motion":{"profile":"smooth"})")).find("axes[1].motion.profile"),
            std::string::npos);
  EXPECT_NE(multiErrorOf(multi(R"(,"motion":{"moves":[{"distance":1}]})"))
                .find("axes[1].motion.moves must be empty"),
            std::string::npos);
  EXPECT_NE(multiErrorOf(multi(R"(,"motion":{"moves":[{"distanse":1}]})"))
                .find("axes[1].motion.moves[0]"),
            std::string::npos);
  // Arm axis fields.
  const std::string arm_bad =
      R"({"format":"flexteach-project","version":1,"kind":"multi",
          "axes":[{"name":"a","kind":"arm","tip_motion":{"duration":-1}}]})";
  EXPECT_NE(multiErrorOf(arm_bad).find("axes[0].tip_motion.duration"), std::string::npos)
      << multiErrorOf(arm_bad);
  // Axis list and names.
  const std::string head = R"({"format":"flexteach-project","version":1,"kind":"multi",)";
  EXPECT_NE(multiErrorOf(head + R"("name":"x"})").find("axes is required"), std::string::npos);
  EXPECT_NE(multiErrorOf(head + R"("axes":[]})").find("axes must hold 1"), std::string::npos);
  EXPECT_NE(multiErrorOf(head + R"("axes":[{"kind":"belt"}]})").find("axes[0].name is required"),
            std::string::npos);
  EXPECT_NE(
      multiErrorOf(head + R"("axes":[{"name":""}]})").find("axes[0].name must be a non-empty"),
      std::string::npos);
  EXPECT_NE(
      multiErrorOf(head + R"("axes":[{"name":"x"},{"name":"x"}]})").find("axes[1].name \"x\""),
      std::string::npos);
  EXPECT_NE(multiErrorOf(head + R"("axes":[{"name":"x","kind":"linear"}]})").find("axes[0].kind"),
            std::string::npos);
  std::string many = head + R"("axes":[)";
  for (int i = 0; i < 17; ++i)
    many += (i ? "," : "") + std::string(R"({"name":"a)") + std::to_string(i) + "\"}";
  EXPECT_NE(multiErrorOf(many + "]}").find("axes must hold 1 … 16 axes, got 17"),
            std::string::npos);
  EXPECT_NE(multiErrorOf(R"({"format":"flexteach-project","version":1,"kind":"robot"})")
                .find("\"multi\""),
            std::string::npos);
}

TEST(ProjectMulti, BadInertiaTablesAreRejected) {
  auto table = [](const std::string& t) {
    return multiErrorOf(multi(R"(,"load_inertia_table":)" + t));
  };
  EXPECT_NE(table(R"({"position":[0,2,1],"J_L":[1e-5,1e-5,1e-5]})")
                .find("axes[1].load_inertia_table.position must be strictly increasing"),
            std::string::npos);
  EXPECT_NE(table(R"({"position":[0,1,1],"J_L":[1e-5,1e-5,1e-5]})").find("strictly increasing"),
            std::string::npos);
  EXPECT_EQ(table(R"({"position":[0,1],"J_L":[1e-5,0]})"),
            "axes[1].load_inertia_table.J_L[1] must be > 0 kg·m², got 0");
  EXPECT_NE(table(R"({"position":[0,1],"J_L":[1e-5,-2e-5]})").find("J_L[1] must be > 0"),
            std::string::npos);
  EXPECT_NE(table(R"({"position":[0],"J_L":[1e-5]})").find("at least 2 points"), std::string::npos);
  EXPECT_NE(table(R"({"position":[0,1,2],"J_L":[1e-5,2e-5]})").find("same length"),
            std::string::npos);
  EXPECT_NE(table(R"({"position":[0,1],"J_L":[1e-5,"big"]})")
                .find("axes[1].load_inertia_table.J_L[1] must be a number"),
            std::string::npos);
  EXPECT_NE(table(R"({"position":[0,1]})").find("axes[1].load_inertia_table.J_L is required"),
            std::string::npos);
  EXPECT_NE(table(R"({"position":[0,1],"J_L":[1e-5,1e-5],"x":1})")
                .find("unknown key axes[1].load_inertia_table.x"),
            std::string::npos);
  // NaN and inf cannot be written in JSON: the aggregate's validate() catches them.
  LoadInertiaTable t{{0.0, 1.0}, {1e-5, std::numeric_limits<double>::quiet_NaN()}};
  auto r = t.validate("axes[3].load_inertia_table");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "axes[3].load_inertia_table.J_L[1] must be > 0 kg·m², got NaN");
  t = {{0.0, std::numeric_limits<double>::infinity()}, {1e-5, 1e-5}};
  r = t.validate();
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("load_inertia_table.position[1]"), std::string::npos);
  // A table on an arm axis.
  Project p;
  p.kind = ProjectKind::kMulti;
  AxisProject a;
  a.name = "arm";
  a.kind = AxisKind::kArm;
  a.load_inertia_table = LoadInertiaTable{{0, 1}, {1e-5, 1e-5}};
  p.multi.axes.push_back(a);
  auto v = p.validate();
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("axes[0].load_inertia_table is for belt axes only"),
            std::string::npos);
}

TEST(ProjectMulti, TheTableInterpolatesLinearlyAndHoldsItsEnds) {
  const LoadInertiaTable t{{-1.0, 0.0, 2.0}, {4e-5, 2e-5, 3e-5}};
  ASSERT_TRUE(t.validate());
  EXPECT_DOUBLE_EQ(t.at(-2.0), 4e-5);
  EXPECT_DOUBLE_EQ(t.at(-1.0), 4e-5);
  EXPECT_DOUBLE_EQ(t.at(-0.5), 3e-5);
  EXPECT_DOUBLE_EQ(t.at(0.0), 2e-5);
  EXPECT_DOUBLE_EQ(t.at(0.5), 2.25e-5);
  EXPECT_DOUBLE_EQ(t.at(2.0), 3e-5);
  EXPECT_DOUBLE_EQ(t.at(5.0), 3e-5);
}

TEST(ProjectMulti, AxisProjectIsTheAxisAsASingleAxisProject) {
  auto p = parseProject(exampleJson("two-axis.json"));
  ASSERT_TRUE(p);
  auto a = axisProject(*p, 1);
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->kind, ProjectKind::kBelt);
  EXPECT_EQ(a->name, p->name + " / wrist");
  EXPECT_EQ(serializeProject(*a).find("\"axes\":"), std::string::npos);
  EXPECT_EQ(a->belt.drive.K_L, p->multi.axes[1].belt.drive.K_L);
  EXPECT_TRUE(a->validate());
  EXPECT_FALSE(axisProject(*p, 2));
  EXPECT_FALSE(axisProject(defaultProject(), 0));
}

}  // namespace
}  // namespace flexteach::io

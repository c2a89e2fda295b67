#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/ui/params/param_table.hpp"

namespace flexteach::ui {
namespace {

TEST(ParamTable, EveryBeltFieldRoundTripsThroughItsAccessors) {
  for (const ParamMeta& m : paramTable(io::ProjectKind::kBelt)) {
    io::Project p = io::defaultProject();
    const double before = m.get(p);
    const double probe = m.type == ParamType::kChoice ? 1.0 : 0.123;
    m.set(p, probe);
    EXPECT_EQ(m.get(p), probe) << m.key;
    m.set(p, before);
    EXPECT_TRUE(m.get(p) == before || (std::isnan(before) && std::isnan(m.get(p)))) << m.key;
    EXPECT_FALSE(m.unit.isEmpty()) << m.key << " has no unit";
    EXPECT_FALSE(m.tooltip.isEmpty()) << m.key;
  }
}

TEST(ParamTable, DefaultsAreTheCoreDefaults) {
  const io::Project p = io::defaultProject();
  EXPECT_EQ(findParam(io::ProjectKind::kBelt, "drive.J_L")->def, p.belt.drive.J_L);
  EXPECT_EQ(findParam(io::ProjectKind::kBelt, "compensation.gamma")->def, 130.0);
  EXPECT_NE(findParam(io::ProjectKind::kArm, "arm.E"), nullptr);
  EXPECT_EQ(findParam(io::ProjectKind::kBelt, "drive.nope"), nullptr);
}

TEST(ParamTable, CoreMessagesMapToTheirField) {
  io::Project p = io::defaultProject();
  p.belt.drive.J_L = -1e-5;
  p.belt.compensation.gamma = 0.0;
  const auto errors = validationErrors(p);
  ASSERT_EQ(errors.count("drive.J_L"), 1u);
  EXPECT_EQ(errors.at("drive.J_L"), "drive.J_L must be > 0 kg·m², got -1e-05");
  EXPECT_EQ(errors.count("compensation.gamma"), 1u);
  EXPECT_TRUE(validationErrors(io::defaultProject()).empty());
}

TEST(ParamTable, ValuesAreShownShortAndExact) {
  EXPECT_EQ(formatValue(1.5e-5), "1.5e-5");
  EXPECT_EQ(formatValue(5.2355e-4), "0.00052355");
  EXPECT_EQ(formatValue(4314.0), "4314");
  EXPECT_EQ(formatValue(7e10), "7e10");
  EXPECT_EQ(formatValue(0.00025), "0.00025");
  EXPECT_EQ(formatValue(std::nan("")), "—");
}

}  // namespace
}  // namespace flexteach::ui

// Error::field: the JSON path of the field an error is about, filled by the validate helpers and
// failAt, kept by withContext, re-rooted by under.
#include <gtest/gtest.h>

#include <cmath>

#include "flexteach/common/error.hpp"
#include "flexteach/common/validate.hpp"

namespace flexteach {
namespace {

TEST(ErrorField, TheValidateHelpersNameTheirField) {
  EXPECT_EQ(requirePositive("drive.K_L", -1.0, "N·m/rad").error().field, "drive.K_L");
  EXPECT_EQ(requirePositive("drive.K_L", NAN, "N·m/rad").error().field, "drive.K_L");
  EXPECT_EQ(requireNonNegative("drive.D_L", -1e-9, "N·m·s/rad").error().field, "drive.D_L");
  EXPECT_EQ(requireFinite("motion.distance", INFINITY, "rad").error().field, "motion.distance");
  EXPECT_EQ(requireInRange("compensation.gamma", 2e6, 1e-3, 1e6, "rad/s").error().field,
            "compensation.gamma");
  EXPECT_EQ(requireIntInRange("ilt.k", 0, 1, 65536).error().field, "ilt.k");
  // The message is as before: it names the field first.
  EXPECT_EQ(requirePositive("drive.J_L", -1e-5, "kg·m²").error().message,
            "drive.J_L must be > 0 kg·m², got -1e-05");
  EXPECT_TRUE(requirePositive("drive.K_L", 1.0, "N·m/rad"));
}

TEST(ErrorField, FailAtAndFailDiffer) {
  const Error at = failAt(ErrorCode::kParse, "motion.T", "motion.T must be a number").value();
  EXPECT_EQ(at.code, ErrorCode::kParse);
  EXPECT_EQ(at.field, "motion.T");
  EXPECT_EQ(at.message, "motion.T must be a number");
  EXPECT_EQ(fail(ErrorCode::kNotConverged, "drive.K_L: no fit").value().field, "");
}

TEST(ErrorField, WithContextKeepsTheField) {
  const Error e =
      Error{ErrorCode::kInvalidArgument, "drive.K_L must be > 0", "drive.K_L"}.withContext(
          "project.json");
  EXPECT_EQ(e.message, "project.json: drive.K_L must be > 0");
  EXPECT_EQ(e.field, "drive.K_L");
}

TEST(ErrorField, UnderPrefixesTheFieldAndAMessageThatStartsWithIt) {
  const Error e{ErrorCode::kInvalidArgument, "drive.K_L must be > 0 N·m/rad, got -1", "drive.K_L"};
  const Error u = e.under("axes[1]");
  EXPECT_EQ(u.field, "axes[1].drive.K_L");
  EXPECT_EQ(u.message, "axes[1].drive.K_L must be > 0 N·m/rad, got -1");
  EXPECT_EQ(u.code, e.code);
  // Twice: the outer root in front.
  EXPECT_EQ(u.under("robot").field, "robot.axes[1].drive.K_L");
  EXPECT_EQ(u.under("robot").message, "robot.axes[1].drive.K_L must be > 0 N·m/rad, got -1");
  // An array element's field, and a message naming the section without the element.
  const Error table{ErrorCode::kInvalidArgument,
                    "load_inertia_table.position must be strictly increasing",
                    "load_inertia_table.position[2]"};
  EXPECT_EQ(table.under("axes[0]").field, "axes[0].load_inertia_table.position[2]");
  EXPECT_EQ(table.under("axes[0]").message,
            "axes[0].load_inertia_table.position must be strictly increasing");
}

TEST(ErrorField, UnderKeepsOtherMessagesAndFieldlessErrors) {
  // A message that starts with a label, not the field: only the field moves.
  const Error labelled{ErrorCode::kInfeasible, "axes[1] (wrist): motion.v_max cannot be reached",
                       "motion.v_max"};
  EXPECT_EQ(labelled.under("axes[1]").message, labelled.message);
  EXPECT_EQ(labelled.under("axes[1]").field, "axes[1].motion.v_max");
  // "drives" is not the section "drive".
  const Error word{ErrorCode::kInvalidArgument, "drives disagree", "drive.K_L"};
  EXPECT_EQ(word.under("axes[0]").message, "drives disagree");
  // No field: unchanged, whatever the message starts with.
  const Error none{ErrorCode::kNotConverged, "drive.K_L fit diverged"};
  EXPECT_EQ(none.under("axes[0]").message, none.message);
  EXPECT_EQ(none.under("axes[0]").field, "");
  // No root: unchanged.
  EXPECT_EQ(labelled.under("").field, "motion.v_max");
}

}  // namespace
}  // namespace flexteach

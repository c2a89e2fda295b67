// The optional "excitation" section of a belt project: strict parsing with JSON paths,
// canonical round trip (the hash covers it), validation naming the field.
#include <gtest/gtest.h>

#include <string>

#include "flexteach/io/project.hpp"

namespace flexteach::io {
namespace {

std::string withExcitation(const std::string& section) {
  return R"({"format":"flexteach-project","version":1,"kind":"belt",
             "drive":{"K_L":0.5,"D_L":2e-5},"motion":{"T":0.00025},
             "excitation":)" +
         section + "}";
}

std::string excitationErrorOf(const std::string& section) {
  auto p = parseProject(withExcitation(section));
  return p ? std::string("accepted") : p.error().message;
}

TEST(ProjectExcitation, AbsentSectionIsNotWrittenAndKeepsTheHash) {
  const Project p = defaultProject();
  EXPECT_FALSE(p.belt.excitation.has_value());
  EXPECT_EQ(serializeProject(p).find("excitation"), std::string::npos);
}

TEST(ProjectExcitation, ParsesEveryKeyAndRoundTripsCanonically) {
  auto p = parseProject(withExcitation(R"({"kind":"prbs","f_low_hz":5,"f_high_hz":400,
      "duration_s":3,"period_samples":4096,"periods":3,"discard_periods":2,"amplitude":0.002,
      "margin":0.8,"prbs_order":11,"divider":2,"fade_s":0.01,"base":"move",
      "start_position":1.5})"));
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_TRUE(p->belt.excitation.has_value());
  const ExcitationSection& e = *p->belt.excitation;
  EXPECT_EQ(e.kind, excitation::SignalKind::kPrbs);
  EXPECT_EQ(e.f_low_hz, 5.0);
  EXPECT_EQ(e.f_high_hz, 400.0);
  EXPECT_EQ(e.period_samples, 4096);
  EXPECT_EQ(e.periods, 3);
  EXPECT_EQ(e.discard_periods, 2);
  EXPECT_EQ(e.prbs_order, 11);
  EXPECT_EQ(e.divider, 2);
  EXPECT_EQ(e.base, ExcitationBase::kMove);
  EXPECT_EQ(e.start_position, 1.5);
  const std::string text = serializeProject(*p);
  auto back = parseProject(text);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(serializeProject(*back), text);
  Project changed = *back;
  changed.belt.excitation->amplitude = 0.003;
  EXPECT_NE(projectHash(changed), projectHash(*back));
  Project without = *back;
  without.belt.excitation.reset();
  EXPECT_NE(projectHash(without), projectHash(*back));
}

TEST(ProjectExcitation, EmptySectionTakesTheDefaults) {
  auto p = parseProject(withExcitation("{}"));
  ASSERT_TRUE(p) << p.error().message;
  ASSERT_TRUE(p->belt.excitation.has_value());
  EXPECT_EQ(p->belt.excitation->kind, excitation::SignalKind::kMultisine);
  EXPECT_EQ(p->belt.excitation->f_low_hz, 0.0);  // the default band, resolved when designed
  auto d = p->belt.excitation->designParams(p->belt.drive, p->belt.motion.T);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_GT(d->signal.f_low_hz, 0.0);
  EXPECT_LT(d->signal.f_low_hz, d->signal.f_high_hz);
}

TEST(ProjectExcitation, StrictParsingNamesThePath) {
  EXPECT_NE(excitationErrorOf(R"({"f_hi_hz":100})").find("unknown key excitation.f_hi_hz"),
            std::string::npos);
  EXPECT_NE(
      excitationErrorOf(R"({"f_high_hz":null})").find("excitation.f_high_hz must not be null"),
      std::string::npos);
  EXPECT_NE(excitationErrorOf("null").find("excitation must be an object"), std::string::npos);
  EXPECT_NE(excitationErrorOf("[]").find("excitation must be a JSON object"), std::string::npos);
  EXPECT_NE(excitationErrorOf(R"({"periods":"4"})").find("excitation.periods must be an integer"),
            std::string::npos);
  EXPECT_NE(excitationErrorOf(R"({"periods":2.5})").find("excitation.periods must be an integer"),
            std::string::npos);
  EXPECT_NE(
      excitationErrorOf(R"({"amplitude":"big"})").find("excitation.amplitude must be a number"),
      std::string::npos);
  EXPECT_NE(excitationErrorOf(R"({"kind":"sine"})").find("excitation.kind must be"),
            std::string::npos);
  EXPECT_NE(excitationErrorOf(R"({"base":"moving"})").find("excitation.base must be"),
            std::string::npos);
}

TEST(ProjectExcitation, ValidationNamesTheFieldTheValueAndTheRange) {
  // Nyquist at T = 0.25 ms is 2000 Hz.
  const std::string nyq = excitationErrorOf(R"({"f_low_hz":10,"f_high_hz":2500})");
  EXPECT_NE(nyq.find("excitation.f_high_hz"), std::string::npos) << nyq;
  EXPECT_NE(nyq.find("2500"), std::string::npos) << nyq;
  const std::string dur =
      excitationErrorOf(R"({"kind":"chirp_linear","f_low_hz":1,"duration_s":0.5})");
  EXPECT_NE(dur.find("excitation.duration_s"), std::string::npos) << dur;
  EXPECT_NE(
      excitationErrorOf(R"({"periods":2,"discard_periods":2})").find("excitation.discard_periods"),
      std::string::npos);
  EXPECT_NE(excitationErrorOf(R"({"margin":1.5})").find("excitation.margin"), std::string::npos);
  EXPECT_NE(excitationErrorOf(R"({"f_low_hz":-1})").find("excitation.f_low_hz"), std::string::npos);
  EXPECT_NE(excitationErrorOf(R"({"kind":"prbs","prbs_order":30})").find("excitation.prbs_order"),
            std::string::npos);
}

}  // namespace
}  // namespace flexteach::io

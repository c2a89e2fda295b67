// View → Bode: the model's Bode plot, computed off the GUI thread, against the core's belt model
// and lti responses (not against numbers written here), the resonance marker at the model's
// resonance_hz, every axis labelled with its unit, the arm's G_tip and a multi project's message.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QUndoStack>
#include <cmath>
#include <numbers>

#include "flexteach/arm/beam_model.hpp"
#include "flexteach/belt/belt_model.hpp"
#include "flexteach/lti/frequency_response.hpp"
#include "flexteach/ui/app/bode_controller.hpp"
#include "flexteach/ui/main_window.hpp"
#include "flexteach/ui/plot/plot_panel.hpp"
#include "flexteach/ui/presenters/bode_presenter.hpp"
#include "flexteach/ui/presenters/bode_view_model.hpp"
#include "flexteach/ui/presenters/project_document.hpp"
#include "flexteach/ui/views/bode_dialog.hpp"
#include "ui_test_support.hpp"

namespace flexteach::ui {
namespace {

using test::saveShot;
using test::waitFor;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

TEST(BodeViewModel, BeltCurvesAreTheCoreResponses) {
  const io::Project p = io::defaultProject();
  auto data = modelBode(p);
  ASSERT_TRUE(data) << data.error().message;
  auto model = belt::makeBeltModel(p.belt.drive);
  ASSERT_TRUE(model);
  auto zoh = lti::discretize(model->physical, p.belt.motion.T, lti::Hold::kZoh);
  ASSERT_TRUE(zoh);
  ASSERT_EQ(data->curves.size(), 6u);  // motor, load, ratio; continuous and ZOH
  const BodeCurve& motor = data->curves[0];
  const BodeCurve& load_zoh = data->curves[4];
  EXPECT_EQ(motor.group, QStringLiteral("model_motor"));
  EXPECT_EQ(load_zoh.group, QStringLiteral("model_load_zoh"));
  for (std::size_t i = 0; i < motor.f_hz.size(); i += 37) {
    const double w = kTwoPi * motor.f_hz[i];
    const auto c = lti::continuousResponse(model->physical, w);
    const auto d = lti::discreteResponse(*zoh, w);
    ASSERT_TRUE(c && d);
    EXPECT_EQ(motor.H[i], (*c)(0));
    EXPECT_EQ(load_zoh.H[i], (*d)(2));
  }
  EXPECT_LT(motor.f_hz.back(), 0.5 / p.belt.motion.T);  // below the Nyquist frequency
  EXPECT_EQ(data->resonance_hz, model->resonance_hz);
  EXPECT_DOUBLE_EQ(data->antiresonance_hz, std::sqrt(p.belt.drive.K_L / p.belt.drive.J_L) / kTwoPi);
  // dB and unwrapped degrees.
  const auto db = magnitudeDb({{0.1, 0.0}});
  EXPECT_DOUBLE_EQ(db[0], -20.0);
  const auto ph = unwrappedPhaseDeg({{1, 0}, {0, -1}, {-1, -1e-9}, {0, 1}});
  EXPECT_NEAR(ph[2], -180.0, 1e-6);
  EXPECT_NEAR(ph[3], -270.0, 1e-9);
}

TEST(BodeDialog, ShowsTheModelWithResonanceMarkersAndUnits) {
  MainWindow window(io::defaultProject());
  BodeDialog* dialog = window.bode()->showDialog();
  BodePresenter* presenter = window.bode()->presenter();
  ASSERT_TRUE(waitFor([&] { return presenter->result().has_value() && !presenter->isBusy(); }));
  QCoreApplication::processEvents();
  PlotPanel* plot = dialog->plot();
  const PlotSpec& spec = plot->spec();
  EXPECT_TRUE(spec.x_log);
  EXPECT_EQ(spec.x_label, QStringLiteral("frequency f [Hz]"));
  ASSERT_EQ(spec.panels.size(), 2u);  // no coherence without a measurement
  for (const auto& panel : spec.panels) EXPECT_TRUE(panel.y_label.contains(QLatin1Char('[')));
  auto model = belt::makeBeltModel(window.document()->project().belt.drive);
  ASSERT_TRUE(model);
  const auto lines = plot->vlinePositions(QStringLiteral("magnitude"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], model->resonance_hz);
  EXPECT_EQ(plot->vlinePositions(QStringLiteral("phase")), lines);
  ASSERT_EQ(plot->vlineLabels().size(), 2);
  EXPECT_TRUE(plot->vlineLabels()[0].contains(QStringLiteral("resonance")));
  // The magnitude graph is the core's |G_M| in dB.
  const auto g = plot->graphData(QStringLiteral("magnitude"), QStringLiteral("model_motor"));
  ASSERT_TRUE(g);
  const auto c = lti::continuousResponse(model->physical, kTwoPi * g->first[10]);
  EXPECT_NEAR(g->second[10], 20 * std::log10(std::abs((*c)(0))), 1e-12);
  EXPECT_TRUE(dialog->summaryText().contains(QStringLiteral("resonance")));
  saveShot(dialog, "bode.png");

  // An edit of K_L moves the resonance while the dialog is open.
  QSignalSpy done(presenter, &BodePresenter::finished);
  const double K_L = window.document()->project().belt.drive.K_L;
  window.document()->setParameter("drive.K_L", 0.5 * K_L, 0);
  ASSERT_TRUE(waitFor([&] { return done.count() >= 1 && !presenter->isBusy(); }));
  QCoreApplication::processEvents();
  auto softer = belt::makeBeltModel(window.document()->project().belt.drive);
  EXPECT_EQ(dialog->plot()->vlinePositions(QStringLiteral("magnitude"))[0], softer->resonance_hz);
  dialog->close();
  window.document()->undoStack()->setClean();
}

TEST(BodeViewModel, ArmTipResponseWithModesAndMultiRefused) {
  io::Project arm;
  arm.kind = io::ProjectKind::kArm;
  auto data = modelBode(arm);
  ASSERT_TRUE(data) << data.error().message;
  auto beam = arm::BeamModel::make(arm.arm.arm);
  ASSERT_TRUE(beam);
  const auto modes = beam->modes(3);
  ASSERT_EQ(data->markers.size(), 3u);
  EXPECT_DOUBLE_EQ(data->markers[0].x, modes[0].omega / kTwoPi);
  const BodeCurve& tip = data->curves.at(0);
  EXPECT_EQ(tip.H[5], beam->tipTransfer(arm::Complex(0.0, kTwoPi * tip.f_hz[5])));
  io::Project multi;
  multi.kind = io::ProjectKind::kMulti;
  auto refused = modelBode(multi);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("one axis"), std::string::npos);
}

}  // namespace
}  // namespace flexteach::ui

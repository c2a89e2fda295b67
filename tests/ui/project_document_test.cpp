#include <gtest/gtest.h>

#include <cmath>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <fstream>

#include "flexteach/trajectory/planner.hpp"
#include "flexteach/ui/presenters/project_document.hpp"

namespace flexteach::ui {
namespace {

TEST(ProjectDocument, AnEditIsOneUndoStepAndMarksTheProjectModified) {
  ProjectDocument doc;
  QSignalSpy changed(&doc, &ProjectDocument::valuesChanged);
  EXPECT_FALSE(doc.isModified());
  doc.setParameter("drive.J_L", 3e-5, 1);
  EXPECT_EQ(doc.project().belt.drive.J_L, 3e-5);
  EXPECT_TRUE(doc.isModified());
  EXPECT_EQ(changed.count(), 1);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.project().belt.drive.J_L, 2e-5);
  EXPECT_FALSE(doc.isModified());
  doc.undoStack()->redo();
  EXPECT_EQ(doc.project().belt.drive.J_L, 3e-5);
}

TEST(ProjectDocument, ADragOfOneFieldMergesIntoOneStep) {
  ProjectDocument doc;
  for (double g : {131.0, 132.0, 133.0, 134.0}) doc.setParameter("compensation.gamma", g, 7);
  EXPECT_EQ(doc.undoStack()->count(), 1);
  doc.setParameter("compensation.gamma", 140.0, 8);  // a new gesture
  doc.setParameter("drive.Kp", 16.0, 8);             // another field
  EXPECT_EQ(doc.undoStack()->count(), 3);
  doc.undoStack()->undo();
  doc.undoStack()->undo();
  EXPECT_EQ(doc.project().belt.compensation.gamma, 134.0);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.project().belt.compensation.gamma, 130.0);
  // A drag that returns to the start leaves no step behind.
  doc.undoStack()->clear();
  doc.setParameter("compensation.gamma", 131.0, 9);
  doc.setParameter("compensation.gamma", 130.0, 9);
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_FALSE(doc.isModified());
}

// Issue 20.3: undo must never bring back a value the run refuses (a field in red).
TEST(ProjectDocument, UndoStepsFromValidStateToValidStateOverAnInvalidValue) {
  ProjectDocument doc;
  doc.setParameter("drive.J_L", 3e-5, 1);
  doc.setParameter("drive.J_L", -1.0, 2);  // typed by mistake: refused by validate()
  ASSERT_FALSE(doc.project().validate());
  doc.setParameter("drive.Kp", 16.0, 3);   // still invalid: merges too
  doc.setParameter("drive.J_L", 4e-5, 4);  // corrected
  ASSERT_TRUE(doc.project().validate());
  EXPECT_EQ(doc.undoStack()->count(), 2);
  doc.undoStack()->undo();
  EXPECT_TRUE(doc.project().validate());
  EXPECT_EQ(doc.project().belt.drive.J_L, 3e-5);
  EXPECT_NE(doc.project().belt.drive.Kp, 16.0);
  doc.undoStack()->redo();
  EXPECT_EQ(doc.project().belt.drive.J_L, 4e-5);
  EXPECT_EQ(doc.project().belt.drive.Kp, 16.0);
  // A valid project: edits of different fields stay separate steps.
  doc.setParameter("drive.J_L", 5e-5, 5);
  EXPECT_EQ(doc.undoStack()->count(), 3);
  // An invalid value corrected back to where it started leaves no step behind.
  doc.setParameter("drive.J_L", -2.0, 6);
  doc.setParameter("drive.J_L", 5e-5, 7);
  EXPECT_EQ(doc.undoStack()->count(), 3);
  EXPECT_EQ(doc.project().belt.drive.J_L, 5e-5);
}

TEST(ProjectDocument, SaveAsThenOpenGivesTheSameProject) {
  QTemporaryDir dir;
  const QString path = dir.filePath("belt.json");
  ProjectDocument doc;
  doc.setParameter("drive.K_L", 12.5, 1);
  doc.setParameter("motion.motor_limits.torque", 0.8, 2);
  doc.setParameter("compensation.method", 3, -1);
  ASSERT_TRUE(doc.saveAs(path));
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.filePath(), path);
  ProjectDocument other;
  ASSERT_TRUE(other.open(path));
  EXPECT_EQ(io::serializeProject(other.project()), io::serializeProject(doc.project()));
  EXPECT_EQ(other.project().belt.compensation.method, compensation::Method::kTustin);
  EXPECT_EQ(other.undoStack()->count(), 0);
}

// The jerk limit is an optional field of the parameter table: set, the objective is the S-curve.
TEST(ProjectDocument, TheJerkLimitMakesTheObjectiveAnSCurve) {
  ProjectDocument doc;
  EXPECT_TRUE(std::isnan(doc.value("motion.j_max")));
  doc.setParameter("motion.j_max", 2e6, 1);
  ASSERT_TRUE(doc.project().belt.motion.j_max);
  EXPECT_DOUBLE_EQ(*doc.project().belt.motion.j_max, 2e6);
  auto plan = trajectory::planTrajectory(doc.project().belt.motion);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->kind, trajectory::ProfileKind::kSCurve);
  doc.undoStack()->undo();
  EXPECT_FALSE(doc.project().belt.motion.j_max);
}

TEST(ProjectDocument, ACorruptFileKeepsTheCurrentProject) {
  QTemporaryDir dir;
  const QString path = dir.filePath("corrupt.json");
  std::ofstream(path.toStdString()) << "{ \"format\": \"flexteach-project\", \"version\": 1, ";
  ProjectDocument doc;
  doc.setParameter("drive.Kp", 20.0, 1);
  QSignalSpy reset(&doc, &ProjectDocument::projectReset);
  auto r = doc.open(path);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("corrupt.json"), std::string::npos) << r.error().message;
  EXPECT_EQ(reset.count(), 0);
  EXPECT_EQ(doc.project().belt.drive.Kp, 20.0);
  EXPECT_TRUE(doc.isModified());
}

}  // namespace
}  // namespace flexteach::ui

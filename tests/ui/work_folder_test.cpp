// The file dialogs' common start folder (WorkFolder, app/settings.hpp) and the export's suggested
// file name.
#include <gtest/gtest.h>

#include <QDir>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/ui/app/settings.hpp"
#include "flexteach/ui/presenters/export_presenter.hpp"
#include "ui_fixtures.hpp"

namespace flexteach::ui {
namespace {

TEST(WorkFolder, LastChosenElseTheProjectsElseDocuments) {
  QSettings().remove(QStringLiteral("files/work_folder"));
  const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  EXPECT_EQ(WorkFolder::get(), documents);
  QTemporaryDir project_dir, chosen_dir;
  const QString project = QDir(project_dir.path()).filePath(QStringLiteral("axis.json"));
  EXPECT_EQ(WorkFolder::get(project), project_dir.path());
  WorkFolder::remember(QDir(chosen_dir.path()).filePath(QStringLiteral("scope.csv")));
  EXPECT_EQ(WorkFolder::get(), chosen_dir.path());
  EXPECT_EQ(WorkFolder::get(project), chosen_dir.path());  // one folder for every dialog
  EXPECT_EQ(WorkFolder::fileIn(QStringLiteral("x.pdf")),
            QDir(chosen_dir.path()).filePath(QStringLiteral("x.pdf")));
  const QString gone = chosen_dir.path();
  chosen_dir.remove();
  EXPECT_NE(WorkFolder::get(), gone);  // a folder that no longer exists is not offered
  QSettings().remove(QStringLiteral("files/work_folder"));
}

TEST(ExportPresenter, SuggestedNameHasNoTrailingSeparator) {
  RunOutcome outcome = test::paperRun();
  auto run = std::make_shared<pipeline::BeltRun>(*outcome.belt);
  run->name = "Soft belt drive: measuring (multisine 5–120 Hz)";
  outcome.belt = run;
  ExportPresenter presenter(outcome);
  const QString name = presenter.suggestedFileName();
  EXPECT_TRUE(name.startsWith(QStringLiteral("Soft-belt-drive-measuring-multisine-5-120-Hz.")))
      << name.toStdString();
  EXPECT_FALSE(name.contains(QStringLiteral("-.")));
}

}  // namespace
}  // namespace flexteach::ui

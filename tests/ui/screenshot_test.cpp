// `flexteach --screenshot FILE --size WxH` as the README uses it.
#include <gtest/gtest.h>

#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

namespace {

TEST(Screenshot, WritesANonBlankPngOfTheRequestedSize) {
  QTemporaryDir dir;
  const QString png = dir.filePath("shot.png");
  QProcess gui;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  gui.setProcessEnvironment(env);
  gui.start(FLEXTEACH_GUI, {"--screenshot", png, "--size", "1000x700"});
  ASSERT_TRUE(gui.waitForFinished(120000));
  EXPECT_EQ(gui.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(gui.exitCode(), 0) << gui.readAllStandardError().toStdString();
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(1000, 700));
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 7) {
    for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
  }
  EXPECT_GT(colours.size(), 20);  // curves, text and widgets, not a blank window
}

TEST(Screenshot, ABadProjectFileExitsWithTwo) {
  QTemporaryDir dir;
  QProcess gui;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_QPA_PLATFORM", "offscreen");
  gui.setProcessEnvironment(env);
  gui.start(FLEXTEACH_GUI, {dir.filePath("missing.json"), "--screenshot", dir.filePath("x.png")});
  ASSERT_TRUE(gui.waitForFinished(60000));
  EXPECT_EQ(gui.exitCode(), 2);
  EXPECT_TRUE(gui.readAllStandardError().contains("missing.json"));
}

}  // namespace

// Entry point of the editor tests: GoogleTest inside a QApplication.
// QSettings and the autosave's recovery file are redirected to a private temporary XDG_CONFIG_HOME so tests never touch
// the user's settings.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QSurfaceFormat>
#include <QTemporaryDir>

#include "zoo/ui/viewport.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
#if ZOO_UI_TEST_OFFSCREEN
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
#endif
  QTemporaryDir config;
  qputenv("XDG_CONFIG_HOME", QDir(config.path()).absolutePath().toLocal8Bit());
  qputenv("XDG_DATA_HOME", QDir(config.path()).absolutePath().toLocal8Bit());  // the autosave's recovery file
  QSurfaceFormat::setDefaultFormat(zoo::ui::editor_surface_format());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("ZooWorldTest"));
  QApplication::setApplicationName(QStringLiteral("ZooWorldTest"));
  return RUN_ALL_TESTS();
}

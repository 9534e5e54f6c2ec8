// SPDX-License-Identifier: GPL-3.0-or-later
// hairflow-gui: the HairFlow desktop application. Usage: hairflow-gui [document.json | head mesh]
#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QSurfaceFormat>

#include "main_window.h"

int main(int argc, char* argv[]) {
  // VTK needs its OpenGL format before any widget (or the application) exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("HairFlow"));
  QApplication::setApplicationDisplayName(QStringLiteral("HairFlow"));
  QApplication::setOrganizationName(QStringLiteral("HairFlow"));
  QApplication::setOrganizationDomain(QStringLiteral("hairflow.invalid"));

  hf::app::MainWindow window;
  window.show();
  const QStringList arguments = QApplication::arguments();
  if (arguments.size() < 2) {
    window.openExample();
  } else if (!window.openPath(arguments.at(1))) {
    window.newDocument();  // the error is on screen; start on an empty hairstyle
  }
  return QApplication::exec();
}

// SPDX-License-Identifier: GPL-3.0-or-later
#include "file_dialogs.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStringList>

namespace hf::app {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("hf::app::MainWindow", text); }

/// `path` with `suffix` appended when it has none (empty stays empty).
QString withSuffix(QString path, const char* suffix) {
  if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QString::fromLatin1(suffix);
  return path;
}

}  // namespace

QString askDocumentToOpen(QWidget* parent, const QString& folder) {
  return QFileDialog::getOpenFileName(parent, tr("Open Hairstyle"), folder,
                                      tr("HairFlow documents (*.json);;All files (*)"));
}

QString askDocumentToSave(QWidget* parent, const QString& start) {
  return withSuffix(QFileDialog::getSaveFileName(parent, tr("Save Hairstyle As"), start,
                                                 tr("HairFlow documents (*.json)")),
                    ".json");
}

QString askHeadMesh(QWidget* parent, const QString& folder) {
  return QFileDialog::getOpenFileName(parent, tr("Open Head Mesh"), folder,
                                      tr("Meshes (*.obj *.ply *.off *.stl);;All files (*)"));
}

QString askStrandsFile(QWidget* parent, const QString& start) {
  const QString vtp = tr("VTK PolyData (*.vtp)");
  const QString obj = tr("Wavefront OBJ (*.obj)");
  const QString hair = tr("Cem Yuksel hair (*.hair)");
  const QString usda = tr("USD ASCII (*.usda)");
  QString filter = vtp;
  const QString path = QFileDialog::getSaveFileName(
      parent, tr("Export Strands"), start, QStringList{vtp, obj, hair, usda}.join(";;"), &filter);
  return withSuffix(path, filter == obj    ? ".obj"
                          : filter == hair ? ".hair"
                          : filter == usda ? ".usda"
                                           : ".vtp");
}

QString askFieldFile(QWidget* parent, const QString& start) {
  return withSuffix(
      QFileDialog::getSaveFileName(parent, tr("Export Field"), start, tr("VTK ImageData (*.vti)")),
      ".vti");
}

QString askScreenshotFile(QWidget* parent) {
  return withSuffix(QFileDialog::getSaveFileName(parent, tr("Save Screenshot"),
                                                 QDir::homePath() + "/hairflow.png",
                                                 tr("PNG images (*.png)")),
                    ".png");
}

UnsavedAnswer askAboutUnsavedChanges(QWidget* parent) {
  const auto answer = QMessageBox::warning(
      parent, tr("Unsaved Changes"),
      tr("The hairstyle has unsaved changes.\nDo you want to save them?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return UnsavedAnswer::Save;
  return answer == QMessageBox::Discard ? UnsavedAnswer::Discard : UnsavedAnswer::Cancel;
}

}  // namespace hf::app

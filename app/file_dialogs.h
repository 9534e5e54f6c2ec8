// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

class QWidget;

namespace hf::app {

// === The window's file dialogs (each returns an empty path when cancelled)

/// \brief A hairstyle document to open, starting in `folder`.
QString askDocumentToOpen(QWidget* parent, const QString& folder);
/// \brief Where to save the document, starting at `start`; ".json" is added without a suffix.
QString askDocumentToSave(QWidget* parent, const QString& start);
/// \brief A head mesh (OBJ, PLY, OFF, STL), starting in `folder`.
QString askHeadMesh(QWidget* parent, const QString& folder);
/// \brief Where to export strands, starting at `start`; the chosen filter's suffix (.vtp,
/// .obj, .hair, .usda) is added without one.
QString askStrandsFile(QWidget* parent, const QString& start);
/// \brief Where to export the field, starting at `start`; ".vti" is added without a suffix.
QString askFieldFile(QWidget* parent, const QString& start);
/// \brief Where to save a screenshot (in the home folder); ".png" is added without a suffix.
QString askScreenshotFile(QWidget* parent);

/// \brief What to do with unsaved changes.
enum class UnsavedAnswer { Save, Discard, Cancel };
/// \brief Asks whether to save the unsaved changes (Save is the default).
UnsavedAnswer askAboutUnsavedChanges(QWidget* parent);

}  // namespace hf::app

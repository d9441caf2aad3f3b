#include "zoo/ui/prompts.h"

#include "zoo/ui/gait_dialog.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QObject>

#include "zoo/ui/export_dialog.h"

namespace zoo::ui {

void DialogPrompts::error(const QString& title, const QString& text) { QMessageBox::critical(parent_, title, text); }

UnsavedAnswer DialogPrompts::unsaved_changes(const QString& text) {
  switch (QMessageBox::warning(parent_, QObject::tr("Unsaved changes"), text,
                               QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save)) {
    case QMessageBox::Save: return UnsavedAnswer::Save;
    case QMessageBox::Discard: return UnsavedAnswer::Discard;
    default: return UnsavedAnswer::Cancel;
  }
}

QString DialogPrompts::save_project_path(const QString& suggestion) {
  return QFileDialog::getSaveFileName(parent_, QObject::tr("Save Project"), suggestion,
                                      QObject::tr("ZooWorld projects (*.zoo)"));
}

QString DialogPrompts::export_skeleton_path(const QString& suggestion) {
  return QFileDialog::getSaveFileName(parent_, QObject::tr("Export Skeleton"), suggestion,
                                      QObject::tr("Skeleton, the original's text format (*.txt)"));
}

bool DialogPrompts::recover(const QString& text) {
  return QMessageBox::question(parent_, QObject::tr("Recover work"), text, QMessageBox::Yes | QMessageBox::No) ==
         QMessageBox::Yes;
}

bool DialogPrompts::export_options(ExportDialog& dialog) { return dialog.exec() == QDialog::Accepted; }
bool DialogPrompts::gait_options(GaitDialog& dialog) { return dialog.exec() == QDialog::Accepted; }

}  // namespace zoo::ui

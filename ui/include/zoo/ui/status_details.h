#pragma once
// The full report behind a short status bar message: the status bar has room for one short line (a result
// summary; the rig's own messages follow it within a second), so the details (what the automatic skeleton
// found, which joints lie outside the mesh) go into the status bar's tooltip, one item per line, until the
// next report or the next skeleton change replaces them.
#include <QMainWindow>
#include <QStatusBar>
#include <QString>
#include <QStringList>

namespace zoo::ui {

/// The status bar of `widget`'s main window gets `details` as its tooltip (empty: none). Nothing happens
/// outside a main window.
inline void set_status_details(QWidget* widget, const QString& details) {
  if (auto* window = widget ? qobject_cast<QMainWindow*>(widget->window()) : nullptr)
    window->statusBar()->setToolTip(details);
}

/// "a; b; c" as one item per line, for a tooltip.
inline QString details_lines(const QString& text) {
  QStringList items = text.split(QStringLiteral("; "), Qt::SkipEmptyParts);
  for (QString& s : items) s = s.trimmed();
  return items.join(QLatin1Char('\n'));
}

}  // namespace zoo::ui

#pragma once
// The full report behind a short status bar message: the status bar has room for one short line (a result
// summary; the rig's own messages follow it within a second), so the details (what the automatic skeleton
// found, which joints lie outside the mesh) go into the status bar's tooltip, one item per line, until the
// next report or the next skeleton change replaces them.
#include <QMainWindow>
#include <QStatusBar>
#include <QString>

namespace zoo::ui {

/// The status bar of `widget`'s main window gets `details` as its tooltip (empty: none). Nothing happens
/// outside a main window.
inline void set_status_details(QWidget* widget, const QString& details) {
  if (auto* window = widget ? qobject_cast<QMainWindow*>(widget->window()) : nullptr)
    window->statusBar()->setToolTip(details);
}

/// "a; b (c; d); e" as one item per line ("a", "b (c; d)", "e"), for a tooltip.
inline QString details_lines(const QString& text) {
  QString out;
  int depth = 0;
  for (qsizetype i = 0; i < text.size(); ++i) {
    const QChar c = text[i];
    depth += c == QLatin1Char('(') ? 1 : c == QLatin1Char(')') && depth > 0 ? -1 : 0;
    if (c == QLatin1Char(';') && depth == 0) {
      out += QLatin1Char('\n');
      while (i + 1 < text.size() && text[i + 1] == QLatin1Char(' ')) ++i;
    } else {
      out += c;
    }
  }
  return out.trimmed();
}

}  // namespace zoo::ui

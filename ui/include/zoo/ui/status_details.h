#pragma once
// The full report behind a short status bar message: the status bar has room for one short line (a result
// summary); the details (what the automatic skeleton found, which joints lie outside the mesh) go into the
// status bar's tooltip while that message is shown, one item per line.
#include <QMainWindow>
#include <QStatusBar>
#include <QString>
#include <QStringList>
#include <memory>

namespace zoo::ui {

/// If the status bar of `widget`'s main window shows `message` now, its tooltip becomes `details` until the
/// message changes (a later message or its timeout). Nothing happens outside a main window.
inline void attach_status_details(QWidget* widget, const QString& message, const QString& details) {
  auto* window = widget ? qobject_cast<QMainWindow*>(widget->window()) : nullptr;
  if (!window) return;
  QStatusBar* bar = window->statusBar();
  if (bar->currentMessage() != message) return;
  bar->setToolTip(details);
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection = QObject::connect(bar, &QStatusBar::messageChanged, bar, [bar, message, connection](const QString& m) {
    if (m == message) return;
    bar->setToolTip(QString());
    QObject::disconnect(*connection);
  });
}

/// "a; b; c" as one item per line, for a tooltip.
inline QString details_lines(const QString& text) {
  QStringList items = text.split(QStringLiteral("; "), Qt::SkipEmptyParts);
  for (QString& s : items) s = s.trimmed();
  return items.join(QLatin1Char('\n'));
}

}  // namespace zoo::ui

#include "zoo/ui/help_dialogs.h"

#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "zoo/ui/key_bindings.h"
#include "zoo/version.h"

namespace zoo::ui {

void show_shortcuts_dialog(QWidget* parent) {
  auto* dlg = new QDialog(parent);
  dlg->setObjectName(QStringLiteral("ShortcutsDialog"));
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  dlg->setWindowTitle(QObject::tr("Keyboard Shortcuts — ZooWorld"));
  auto* table = new QTableWidget(dlg);
  table->setObjectName(QStringLiteral("ShortcutsTable"));
  const auto& keys = key_bindings();
  table->setColumnCount(3);
  table->setRowCount(static_cast<int>(keys.size()));
  table->setHorizontalHeaderLabels({QObject::tr("Input"), QObject::tr("Action"), QObject::tr("From")});
  for (int r = 0; r < static_cast<int>(keys.size()); ++r) {
    auto* in = new QTableWidgetItem(keys[r].input);
    QFont f = in->font();
    f.setBold(true);
    in->setFont(f);
    table->setItem(r, 0, in);
    table->setItem(r, 1, new QTableWidgetItem(keys[r].action));
    table->setItem(
        r, 2, new QTableWidgetItem(keys[r].original ? QObject::tr("original (Table 1)") : QObject::tr("ZooWorld")));
  }
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  table->setWordWrap(true);
  // Rows fit their wrapped text at the table's real width: again whenever a column's width changes (the first
  // layout, a resize of the dialog), not only at the initial width, which left rows of uneven heights.
  QObject::connect(table->horizontalHeader(), &QHeaderView::sectionResized, table,
                   [table] { table->resizeRowsToContents(); });
  table->resizeRowsToContents();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dlg);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dlg, &QDialog::close);
  auto* layout = new QVBoxLayout(dlg);
  layout->addWidget(
      new QLabel(QObject::tr("The first eight rows are the original prototype's controls (report, Table 1)."), dlg));
  layout->addWidget(table);
  layout->addWidget(buttons);
  dlg->resize(760, 620);
  dlg->show();
}

void show_about_dialog(QWidget* parent, const QString& engine, const QString& gl_info) {
  QMessageBox::about(
      parent, QObject::tr("About ZooWorld"),
      QObject::tr("<h3>ZooWorld %1</h3>"
                  "<p>Pose and animate animal meshes with skeleton-based As-Rigid-As-Possible deformation.</p>"
                  "<p>Pose engine: %2<br>%3<br>Qt %4</p>")
          .arg(QStringLiteral(ZOO_VERSION_STRING), engine, gl_info, QString::fromLatin1(qVersion())));
}

}  // namespace zoo::ui

#include "zoo/ui/action_manager.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QWidget>

#include "zoo/ui/viewport.h"

namespace zoo::ui {

void apply_action_spec(QAction* a, const ActionSpec& spec, bool set_text) {
  a->setObjectName(QLatin1String(spec.id));
  if (set_text) a->setText(action_text(spec));
  a->setShortcuts(QList<QKeySequence>(spec.keys.begin(), spec.keys.end()));
  a->setCheckable(spec.checkable);
  const QString help = action_help(spec);
  if (!help.isEmpty()) {
    a->setStatusTip(help);
    const QString key = spec.keys.empty() ? QString() : spec.keys.front().toString(QKeySequence::NativeText);
    a->setToolTip(key.isEmpty() ? help : QStringLiteral("%1 (%2)").arg(help, key));
  }
}

QAction* make_action(const ActionSpec& spec, QWidget* owner, Viewport* viewport) {
  auto* a = new QAction(owner);
  apply_action_spec(a, spec);
  owner->addAction(a);  // window-wide shortcuts even when the menu bar is hidden
  if (spec.scope == ActionScope::Viewport && spec.run && viewport)
    QObject::connect(a, &QAction::triggered, viewport, [run = spec.run, viewport] { run(*viewport); });
  return a;
}

std::map<QString, QAction*> make_actions(ActionScope scope, QWidget* owner, Viewport* viewport) {
  std::map<QString, QAction*> out;
  for (const ActionSpec& spec : action_table())
    if (spec.scope == scope) out[QLatin1String(spec.id)] = make_action(spec, owner, viewport);
  return out;
}

std::map<QString, QMenu*> build_menus(QMenuBar* bar, const std::function<QAction*(const char* id)>& lookup) {
  std::map<QString, QMenu*> menus;
  std::map<QMenu*, int> last_section;
  auto menu_for = [&](const QString& path) {
    QMenu* parent = nullptr;
    QString sofar;
    for (const QString& part : path.split(QLatin1Char('/'))) {
      sofar = sofar.isEmpty() ? part : sofar + QLatin1Char('/') + part;
      auto it = menus.find(sofar);
      if (it == menus.end()) {
        QMenu* m = parent ? parent->addMenu(part) : bar->addMenu(part);
        m->setToolTipsVisible(true);
        it = menus.emplace(sofar, m).first;
      }
      parent = it->second;
    }
    return parent;
  };
  for (const ActionSpec& spec : action_table()) {
    if (!spec.menu) continue;
    QAction* a = lookup(spec.id);
    if (!a) continue;
    const QString path = QString::fromUtf8(spec.menu);
    // A submenu's section decides where it sits in its parent: separators go before it there too.
    const qsizetype slash = path.lastIndexOf(QLatin1Char('/'));
    if (slash > 0 && !menus.count(path)) {
      QMenu* parent = menu_for(path.left(slash));
      auto ls = last_section.find(parent);
      if (ls != last_section.end() && ls->second != spec.section) parent->addSeparator();
      last_section[parent] = spec.section;
    }
    QMenu* m = menu_for(path);
    auto ls = last_section.find(m);
    if (ls != last_section.end() && ls->second != spec.section) m->addSeparator();
    last_section[m] = spec.section;
    m->addAction(a);
  }
  return menus;
}

}  // namespace zoo::ui

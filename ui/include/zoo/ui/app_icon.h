#pragma once
// The application icon: resources/icons/zooworld.svg where Qt's SVG image plugin is installed; otherwise
// the same drawing painted with QPainter (the Debian Qt base packages ship no SVG plugin).
#include <QIcon>

namespace zoo::ui {

QIcon app_icon();

}  // namespace zoo::ui

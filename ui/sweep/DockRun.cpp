#include "DockRun.hpp"

#include "DockForm.hpp"

namespace chainlab::ui {

QString progressText(const RunProgress& p, const QString& unit) {
    QString text = QStringLiteral("%1 / %2 %3").arg(p.done).arg(p.total).arg(unit);
    if (p.failed > 0) text += QObject::tr(", %1 failed").arg(p.failed);
    return text + QObject::tr(" — elapsed %1, remaining ~%2")
                      .arg(durationText(p.elapsedSeconds), durationText(p.remainingSeconds));
}

}  // namespace chainlab::ui

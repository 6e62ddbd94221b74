#include "DockForm.hpp"

#include <QDoubleSpinBox>
#include <QStringList>
#include <cmath>

namespace chainlab::ui {

QDoubleSpinBox* numberBox(double value) {
    auto* box = new QDoubleSpinBox;
    box->setDecimals(5);
    box->setRange(-1e6, 1e6);
    box->setValue(value);
    return box;
}

QString durationText(double seconds) {
    if (!std::isfinite(seconds)) return QStringLiteral("—");
    const int s = static_cast<int>(std::lround(seconds));
    return s < 3600 ? QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QChar('0'))
                    : QStringLiteral("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
}

QString problemLines(const std::vector<Problem>& problems) {
    QStringList lines;
    for (const Problem& p : problems) lines << QString::fromStdString(toString(p));
    return lines.join('\n');
}

}  // namespace chainlab::ui

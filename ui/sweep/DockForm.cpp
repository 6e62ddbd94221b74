#include "DockForm.hpp"

#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>
#include <cmath>
#include <optional>

#include "FigureExportDialog.hpp"
#include "plots/FigureFile.hpp"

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

QLabel* problemsLabel() {
    auto* label = new QLabel;
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #b00020"));
    return label;
}

DockControls addDockControls(QWidget* panel, QFormLayout* form, const QString& hint,
                             bool withProgress) {
    DockControls c;
    c.problems = problemsLabel();
    c.run = new QPushButton(QObject::tr("Run"));
    c.run->setToolTip(QObject::tr("Run in the background from the form's settings"));
    c.cancel = new QPushButton(QObject::tr("Cancel"));
    c.cancel->setToolTip(QObject::tr("Stop at the next step; what is done is kept"));
    c.cancel->setEnabled(false);
    c.exportButton = new QPushButton(QObject::tr("Export…"));
    c.exportButton->setToolTip(QObject::tr("Write the result or the figure to a file"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(c.run);
    buttons->addWidget(c.cancel);
    buttons->addWidget(c.exportButton);
    auto* layout = new QVBoxLayout(panel);
    layout->addLayout(form);
    layout->addLayout(buttons);
    if (withProgress) {
        c.progress = new QProgressBar;
        c.progress->setRange(0, 1);
        c.progress->setValue(0);
        layout->addWidget(c.progress);
    }
    c.status = new QLabel(QObject::tr("Not run"));
    c.status->setWordWrap(true);
    layout->addWidget(c.status);
    layout->addWidget(c.problems);
    if (!hint.isEmpty()) {
        auto* hintLabel = new QLabel(hint);
        hintLabel->setWordWrap(true);
        layout->addWidget(hintLabel);
    }
    layout->addStretch(1);
    return c;
}

QMenu* addExportMenu(QPushButton* button, QLabel* problems, const QString& what,
                     const QString& stem, const QStringList& kinds, ExportWriter write) {
    auto* menu = new QMenu(button);
    for (const QString& kind : kinds) {
        menu->addAction(kind, button, [button, problems, what, stem, kind, write] {
            const QString suffix = kind.toLower();
            const QString path = QFileDialog::getSaveFileName(
                button, QObject::tr("Export %1 as %2").arg(what, kind), stem + '.' + suffix,
                QStringLiteral("%1 (*.%2)").arg(kind, suffix));
            if (path.isEmpty()) return;
            FigureSize size;
            if (kind != QLatin1String("CSV") && kind != QLatin1String("JSON")) {
                const std::optional<FigureSize> chosen =
                    FigureExportDialog::ask(button, QObject::tr("Size of %1").arg(what));
                if (!chosen) return;
                size = *chosen;
            }
            QString error;
            const bool ok = write(kind, path, size, &error);
            if (problems != nullptr)
                problems->setText(
                    ok ? QString()
                       : QObject::tr("Export failed: %1").arg(error.isEmpty() ? path : error));
        });
    }
    button->setMenu(menu);
    return menu;
}

bool exportPlotFigure(QCustomPlot& plot, const QString& path, const FigureSize& size,
                      QString* error) {
    std::string message;
    if (savePlotFigure(plot, size, QFile::encodeName(path).toStdString(), &message)) return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

}  // namespace chainlab::ui

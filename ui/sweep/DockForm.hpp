// Small pieces shared by the analysis docks' forms (Sweep / Map, Bifurcation, Basins, …): the
// number field of a range, the run time as the progress line shows it, the controls under the
// form (Run, Cancel, Export, progress, status, problems) and the Export menu.
#pragma once

#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

#include "chainlab/model/model.hpp"

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QWidget;
class QCustomPlot;

#include "DockRun.hpp"
#include "plots/FigureFile.hpp"

namespace chainlab::ui {

// A field for a range's from / to / step: five decimals, ±10⁶.
QDoubleSpinBox* numberBox(double value);
// "m:ss" below an hour, "h h m min" above; "—" when not known (not finite).
QString durationText(double seconds);
// Problems as the lines shown under a form, "field: message" each.
QString problemLines(const std::vector<Problem>& problems);

// The red, word-wrapped label under a form for its problems.
QLabel* problemsLabel();

// The controls under an analysis dock's form, the same in every dock.
struct DockControls {
    QPushButton* run = nullptr;
    QPushButton* cancel = nullptr;        // disabled until a run starts
    QPushButton* exportButton = nullptr;  // its menu is the dock's (addExportMenu)
    QProgressBar* progress = nullptr;     // null in a dock without a counted run
    QLabel* status = nullptr;             // "Not run" until the first run
    QLabel* problems = nullptr;           // problemsLabel()

    // The widgets a DockRun drives, its progress counting `unit`.
    RunControls runControls(const QString& unit = QStringLiteral("cells")) const {
        return RunControls{run, cancel, progress, status, unit};
    }
};
// Lays out in `panel`'s new column: `form`, then Run, Cancel and Export… in a row, the progress
// bar (if withProgress), the status, the problems and the hint (if any), with the stretch below.
// The buttons carry general tooltips that a dock may make more precise.
DockControls addDockControls(QWidget* panel, QFormLayout* form, const QString& hint = {},
                             bool withProgress = true);

// Writes the export of `kind` ("CSV", "JSON", "PNG", …) to path, a figure of `size`; false with
// the reason.
using ExportWriter = std::function<bool(const QString& kind, const QString& path,
                                        const FigureSize& size, QString* error)>;
// The Export button's menu: one entry per kind, which asks where to write `stem.<kind>` ("Export
// <what> as <kind>"), for a figure (PNG, PDF, SVG) also its size and dpi (FigureExportDialog),
// and calls write; a failure is shown in `problems`. The menu is returned for the dock's own
// entries.
QMenu* addExportMenu(QPushButton* button, QLabel* problems, const QString& what,
                     const QString& stem, const QStringList& kinds, ExportWriter write);
// A plot's figure of `size`, PNG, PDF or SVG by the extension, written atomically.
bool exportPlotFigure(QCustomPlot& plot, const QString& path, const FigureSize& size,
                      QString* error);

}  // namespace chainlab::ui

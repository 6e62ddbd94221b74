// Small pieces shared by the analysis docks' forms (Sweep / Map, Bifurcation, Basins, …): the
// number field of a range, the run time as the progress line shows it, the problems under the
// form and the Export menu.
#pragma once

#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

#include "chainlab/model/model.hpp"

class QDoubleSpinBox;
class QLabel;
class QMenu;
class QPushButton;
class QWidget;
class QCustomPlot;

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

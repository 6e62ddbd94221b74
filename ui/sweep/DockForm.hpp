// Small pieces shared by the analysis docks' forms (Sweep / Map, Bifurcation): the number field
// of a range and the run time as the progress line shows it.
#pragma once

#include <QString>
#include <vector>

#include "chainlab/model/model.hpp"

class QDoubleSpinBox;

namespace chainlab::ui {

// A field for a range's from / to / step: five decimals, ±10⁶.
QDoubleSpinBox* numberBox(double value);
// "m:ss" below an hour, "h h m min" above; "—" when not known (not finite).
QString durationText(double seconds);
// Problems as the lines shown under a form, "field: message" each.
QString problemLines(const std::vector<Problem>& problems);

}  // namespace chainlab::ui

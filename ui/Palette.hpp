// The colours shared by every view (UI.md): one colour per oscillator — X_0 neutral dark grey,
// X_1..X_n Okabe–Ito for n ≤ 8, viridis along the chain beyond — and one cyclic map for the
// phase relative to the exciter, in which in-phase (0) and anti-phase (π) are opposite colours.
#pragma once

#include <QColor>
#include <cstddef>

namespace chainlab::ui {

QColor exciterColour();
// Colour of oscillator i (1..n) in a chain of n.
QColor oscillatorColour(std::size_t i, std::size_t n);
// Cyclic map (twilight-like): phase in radians, any value; 0 light blue-white side → π dark red.
QColor phaseColour(double phase);
// Sequential map for r_max and amplitudes: t in [0, 1].
QColor viridis(double t);

}  // namespace chainlab::ui

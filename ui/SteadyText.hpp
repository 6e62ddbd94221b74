// The status bar's fields that change at every frame (τ, the rate, memory, Δτ_max).
#pragma once

#include <QLabel>
#include <QString>

namespace chainlab::ui {

// Sets the text of a status field that changes at every frame (τ, the rate). A label of fixed
// size takes a new text without a relayout, where any other label's new text relays the whole
// window out (the status bar's size hint is recomputed, then the main window's with its docks):
// the field is given a fixed size on the first call, grown when a text or a font needs more
// room, never shrunk.
void setSteadyText(QLabel* label, const QString& text);

}  // namespace chainlab::ui

#include "SteadyText.hpp"

#include <algorithm>

namespace chainlab::ui {

void setSteadyText(QLabel* label, const QString& text) {
    if (label->text() != text) label->setText(text);
    const QSize hint = label->sizeHint();  // cached by the label until its text or font change
    const int width = std::max(hint.width(), label->minimumWidth());
    if (width > label->maximumWidth() || hint.height() != label->maximumHeight())
        label->setFixedSize(width, hint.height());
}

}  // namespace chainlab::ui

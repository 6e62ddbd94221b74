// A choice of one oscillator X_1..X_n (the section and the spectrum show one at a time): kept
// at its oscillator when the chain's length changes, clamped to the new n.
#pragma once

#include <QComboBox>
#include <QSignalBlocker>
#include <algorithm>
#include <cstddef>

#include "PlotBase.hpp"

namespace chainlab::ui {

class OscillatorBox : public QComboBox {
  public:
    explicit OscillatorBox(QWidget* parent = nullptr) : QComboBox(parent) {
        setSizeAdjustPolicy(QComboBox::AdjustToContents);
    }
    // Items X_1..X_n; the oscillator shown stays (or `preferred` when none was chosen yet).
    void setChain(std::size_t n, std::size_t preferred) {
        if (n == static_cast<std::size_t>(count())) return;
        const std::size_t keep = count() > 0 ? oscillator() : preferred;
        const QSignalBlocker blocker(this);
        clear();
        for (std::size_t i = 1; i <= n; ++i) addItem(oscillatorLabel(i));
        if (n > 0) setCurrentIndex(static_cast<int>(std::clamp<std::size_t>(keep, 1, n) - 1));
    }
    // 1..n; 0 for an empty chain.
    std::size_t oscillator() const {
        return currentIndex() < 0 ? 0 : static_cast<std::size_t>(currentIndex()) + 1;
    }
    void setOscillator(std::size_t i) {
        if (i >= 1 && i <= static_cast<std::size_t>(count()))
            setCurrentIndex(static_cast<int>(i) - 1);
    }
};

}  // namespace chainlab::ui

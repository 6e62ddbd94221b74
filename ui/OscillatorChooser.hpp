// The checkable list of oscillators shown in the plots (one selection for all of them), each
// entry in its oscillator's colour.
#pragma once

#include <QListWidget>
#include <QWidget>
#include <vector>

namespace chainlab::ui {

class OscillatorChooser : public QWidget {
    Q_OBJECT
  public:
    explicit OscillatorChooser(QWidget* parent = nullptr);
    // A chain of n; `chosen` checked (1..n).
    void setChain(std::size_t n, const std::vector<std::size_t>& chosen);
    std::vector<std::size_t> chosen() const;
    void setChosen(const std::vector<std::size_t>& chosen);
    std::size_t size() const { return static_cast<std::size_t>(list_->count()); }

  signals:
    void changed();

  private:
    QListWidget* list_;
    bool filling_ = false;
};

// The default selection for a chain: the figure's oscillators, else all for n ≤ 8, else the
// first, the middle and the last.
std::vector<std::size_t> defaultChosen(std::size_t n, const std::vector<std::size_t>& shown);

}  // namespace chainlab::ui

#include "OscillatorChooser.hpp"

#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

#include "Palette.hpp"
#include "plots/PlotBase.hpp"

namespace chainlab::ui {

std::vector<std::size_t> defaultChosen(std::size_t n, const std::vector<std::size_t>& shown) {
    std::vector<std::size_t> chosen;
    for (std::size_t i : shown)
        if (i >= 1 && i <= n) chosen.push_back(i);
    if (!chosen.empty()) return chosen;
    if (n <= 8) {
        for (std::size_t i = 1; i <= n; ++i) chosen.push_back(i);
        return chosen;
    }
    chosen = {1, (n + 1) / 2, n};
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    return chosen;
}

OscillatorChooser::OscillatorChooser(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    list_ = new QListWidget;
    list_->setToolTip(tr("Oscillators X_i drawn in the plots (X₀, the exciter, always is)"));
    layout->addWidget(list_);
    auto* row = new QHBoxLayout;
    auto* all = new QPushButton(tr("All"));
    auto* none = new QPushButton(tr("None"));
    row->addWidget(all);
    row->addWidget(none);
    layout->addLayout(row);
    auto setAll = [this](bool on) {
        filling_ = true;
        for (int r = 0; r < list_->count(); ++r)
            list_->item(r)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
        filling_ = false;
        emit changed();
    };
    connect(all, &QPushButton::clicked, this, [setAll] { setAll(true); });
    connect(none, &QPushButton::clicked, this, [setAll] { setAll(false); });
    connect(list_, &QListWidget::itemChanged, this, [this] {
        if (!filling_) emit changed();
    });
}

void OscillatorChooser::setChain(std::size_t n, const std::vector<std::size_t>& chosen) {
    filling_ = true;
    list_->clear();
    for (std::size_t i = 1; i <= n; ++i) {
        auto* item = new QListWidgetItem(oscillatorLabel(i), list_);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setForeground(oscillatorColour(i, n));
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
        item->setCheckState(Qt::Unchecked);
    }
    filling_ = false;
    setChosen(chosen);
}

void OscillatorChooser::setChosen(const std::vector<std::size_t>& chosen) {
    filling_ = true;
    for (int r = 0; r < list_->count(); ++r) {
        const bool on = std::find(chosen.begin(), chosen.end(), static_cast<std::size_t>(r + 1)) !=
                        chosen.end();
        list_->item(r)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
    filling_ = false;
    emit changed();
}

std::vector<std::size_t> OscillatorChooser::chosen() const {
    std::vector<std::size_t> out;
    for (int r = 0; r < list_->count(); ++r)
        if (list_->item(r)->checkState() == Qt::Checked)
            out.push_back(static_cast<std::size_t>(r + 1));
    return out;
}

}  // namespace chainlab::ui

#include "ChainTables.hpp"

#include <QHeaderView>
#include <cmath>
#include <limits>

#include "plots/PlotBase.hpp"

namespace chainlab::ui {

namespace {
constexpr int kExactRole = Qt::UserRole + 1;
}

ChainTable::ChainTable(Kind kind, QWidget* parent) : QTableWidget(parent), kind_(kind) {
    QStringList headers;
    if (kind == Kind::Links) {
        headers = {QStringLiteral("α left"),  QStringLiteral("α right"), QStringLiteral("β left"),
                   QStringLiteral("β right"), QStringLiteral("γ left"),  QStringLiteral("γ right")};
        fields_ = {"chain.links.alpha_left", "chain.links.alpha_right", "chain.links.beta_left",
                   "chain.links.beta_right", "chain.links.gamma_left",  "chain.links.gamma_right"};
        setToolTip(
            tr("Coefficients of Eq. 7 per oscillator: linear stiffness α, cubic β and "
               "damping γ of the link to the left neighbour (the exciter for X₁) and to "
               "the right one (zero for X_n)."));
    } else {
        headers = {QStringLiteral("m"), QStringLiteral("k"), QStringLiteral("k'"),
                   QStringLiteral("c")};
        fields_ = {"chain.dimensional.m", "chain.dimensional.k", "chain.dimensional.kp",
                   "chain.dimensional.c"};
        setToolTip(
            tr("Dimensional data of Eq. 6: mass m_i [kg], linear stiffness k_i [N/m], "
               "cubic stiffness k'_i [N/m³] and damping c_i [N·s/m] of link i, which "
               "joins oscillator i−1 to i. Scaled by ω_r = √(k₁/m₁), x_st = m₁g/k₁."));
    }
    setColumnCount(headers.size());
    setHorizontalHeaderLabels(headers);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setDefaultSectionSize(22);
    setMinimumHeight(120);
    connect(this, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (filling_) return;
        bool ok = false;
        const double v = item->text().trimmed().toDouble(&ok);
        filling_ = true;
        item->setData(kExactRole, ok ? v : std::numeric_limits<double>::quiet_NaN());
        filling_ = false;
        emit edited();
    });
}

void ChainTable::setRowCountKeeping(std::size_t n) {
    const int old = rowCount();
    if (old == static_cast<int>(n)) return;
    filling_ = true;
    setRowCount(static_cast<int>(n));
    QStringList labels;
    for (std::size_t i = 1; i <= n; ++i) labels << oscillatorLabel(i);
    setVerticalHeaderLabels(labels);
    for (int r = std::max(old, 0); r < static_cast<int>(n); ++r) {
        for (int c = 0; c < columnCount(); ++c) {
            const QTableWidgetItem* above = r > 0 ? item(r - 1, c) : nullptr;
            const double v = above ? above->data(kExactRole).toDouble() : 1.0;
            auto* it = new QTableWidgetItem(QString::number(v, 'g', 6));
            it->setData(kExactRole, v);
            setItem(r, c, it);
        }
    }
    filling_ = false;
}

std::vector<double> ChainTable::column(int c) const {
    std::vector<double> values;
    for (int r = 0; r < rowCount(); ++r) {
        const QTableWidgetItem* it = item(r, c);
        values.push_back(it ? it->data(kExactRole).toDouble()
                            : std::numeric_limits<double>::quiet_NaN());
    }
    return values;
}

void ChainTable::setColumn(int c, const std::vector<double>& values) {
    for (int r = 0; r < rowCount() && r < static_cast<int>(values.size()); ++r) {
        auto* it = new QTableWidgetItem(QString::number(values[r], 'g', 6));
        it->setData(kExactRole, values[r]);
        setItem(r, c, it);
    }
}

void ChainTable::setLinks(const Chain& chain) {
    filling_ = true;
    setRowCountKeeping(chain.size());
    filling_ = true;
    setColumn(0, chain.alphaLeft);
    setColumn(1, chain.alphaRight);
    setColumn(2, chain.betaLeft);
    setColumn(3, chain.betaRight);
    setColumn(4, chain.gammaLeft);
    setColumn(5, chain.gammaRight);
    filling_ = false;
}

Chain ChainTable::links() const {
    Chain c;
    c.alphaLeft = column(0);
    c.alphaRight = column(1);
    c.betaLeft = column(2);
    c.betaRight = column(3);
    c.gammaLeft = column(4);
    c.gammaRight = column(5);
    return c;
}

void ChainTable::setDimensional(const DimensionalChain& d) {
    filling_ = true;
    setRowCountKeeping(d.m.size());
    filling_ = true;
    setColumn(0, d.m);
    setColumn(1, d.k);
    setColumn(2, d.kp);
    setColumn(3, d.c);
    filling_ = false;
}

DimensionalChain ChainTable::dimensional(double g) const {
    DimensionalChain d;
    d.m = column(0);
    d.k = column(1);
    d.kp = column(2);
    d.c = column(3);
    d.g = g;
    return d;
}

QStringList ChainTable::markProblems(const std::vector<Problem>& problems) {
    filling_ = true;
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < columnCount(); ++c)
            if (QTableWidgetItem* it = item(r, c)) it->setBackground(QBrush());
    QStringList messages;
    for (const Problem& p : problems) {
        const QString field = QString::fromStdString(p.field);
        for (int c = 0; c < fields_.size(); ++c) {
            if (!field.startsWith(fields_[c])) continue;
            const QString rest = field.mid(fields_[c].size());
            if (!rest.isEmpty() && !rest.startsWith(QLatin1Char('['))) continue;
            messages << QString::fromStdString(toString(p));
            const int open = rest.indexOf(QLatin1Char('['));
            const int row =
                open >= 0 ? rest.mid(open + 1, rest.indexOf(']') - open - 1).toInt() : -1;
            if (QTableWidgetItem* it = row >= 0 ? item(row, c) : nullptr)
                it->setBackground(QColor(255, 205, 205));
        }
    }
    filling_ = false;
    return messages;
}

}  // namespace chainlab::ui

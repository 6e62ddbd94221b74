#include "FlowLayout.hpp"

#include <QWidget>
#include <algorithm>
#include <vector>

namespace chainlab::ui {

FlowLayout::FlowLayout(QWidget* parent, int horizontalSpacing, int verticalSpacing)
    : QLayout(parent), horizontal_(horizontalSpacing), vertical_(verticalSpacing) {}

FlowLayout::~FlowLayout() {
    while (QLayoutItem* item = takeAt(0)) delete item;
}

void FlowLayout::addItem(QLayoutItem* item) {
    items_.append(item);
}

QLayoutItem* FlowLayout::itemAt(int index) const {
    return index >= 0 && index < items_.size() ? items_.at(index) : nullptr;
}

QLayoutItem* FlowLayout::takeAt(int index) {
    return index >= 0 && index < items_.size() ? items_.takeAt(index) : nullptr;
}

int FlowLayout::heightForWidth(int width) const {
    return arrange(QRect(0, 0, width, 0), false);
}

QSize FlowLayout::minimumSize() const {
    QSize size;
    for (const QLayoutItem* item : items_)
        if (!item->isEmpty()) size = size.expandedTo(item->sizeHint());
    const QMargins m = contentsMargins();
    return size + QSize(m.left() + m.right(), m.top() + m.bottom());
}

QSize FlowLayout::sizeHint() const {
    int width = 0, height = 0, shown = 0;
    for (const QLayoutItem* item : items_) {
        if (item->isEmpty()) continue;
        width += item->sizeHint().width();
        height = std::max(height, item->sizeHint().height());
        ++shown;
    }
    const QMargins m = contentsMargins();
    return QSize(width + std::max(0, shown - 1) * horizontal_ + m.left() + m.right(),
                 height + m.top() + m.bottom());
}

void FlowLayout::setGeometry(const QRect& rect) {
    QLayout::setGeometry(rect);
    arrange(rect, true);
}

int FlowLayout::arrange(const QRect& rect, bool apply) const {
    const QRect area = rect.marginsRemoved(contentsMargins());
    struct Row {
        std::vector<QLayoutItem*> items;
        int height = 0;
    };
    std::vector<Row> rows(1);
    int x = 0;
    for (QLayoutItem* item : items_) {
        if (item->isEmpty()) continue;
        const QSize hint = item->sizeHint();
        if (!rows.back().items.empty() && x + horizontal_ + hint.width() > area.width()) {
            rows.emplace_back();
            x = 0;
        }
        x += (rows.back().items.empty() ? 0 : horizontal_) + hint.width();
        rows.back().items.push_back(item);
        rows.back().height = std::max(rows.back().height, hint.height());
    }
    int y = area.top();
    for (const Row& row : rows) {
        int left = area.left();
        for (QLayoutItem* item : row.items) {
            const QSize hint = item->sizeHint();
            if (apply)
                item->setGeometry(QRect(QPoint(left, y + (row.height - hint.height()) / 2), hint));
            left += hint.width() + horizontal_;
        }
        y += row.height + vertical_;
    }
    const QMargins m = contentsMargins();
    return y - vertical_ - area.top() + m.top() + m.bottom();
}

}  // namespace chainlab::ui

// A layout that places its items left to right and wraps onto a new row when the width runs
// out, each row's items centred vertically: the chain view's header keeps every control on
// screen at any width instead of hiding the ones that do not fit (as a QToolBar does).
#pragma once

#include <QLayout>
#include <QList>

namespace chainlab::ui {

class FlowLayout : public QLayout {
  public:
    explicit FlowLayout(QWidget* parent = nullptr, int horizontalSpacing = 10,
                        int verticalSpacing = 3);
    ~FlowLayout() override;

    void addItem(QLayoutItem* item) override;
    int count() const override { return static_cast<int>(items_.size()); }
    QLayoutItem* itemAt(int index) const override;
    QLayoutItem* takeAt(int index) override;
    Qt::Orientations expandingDirections() const override { return {}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    QSize minimumSize() const override;  // the widest item: below that nothing can wrap
    QSize sizeHint() const override;     // every item in one row
    void setGeometry(const QRect& rect) override;

  private:
    // Lays the items out in `rect` (moving them when apply) and returns the height used.
    int arrange(const QRect& rect, bool apply) const;

    QList<QLayoutItem*> items_;
    int horizontal_, vertical_;
};

}  // namespace chainlab::ui

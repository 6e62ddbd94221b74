// The size of an exported figure: width × height in pixels, centimetres or inches and the
// resolution in dots per inch, asked before each figure export (live plots and the docks'
// figures) and remembered with QSettings. PNG gets the pixels and the resolution; PDF and SVG
// the physical size (FigureFile).
#pragma once

#include <QDialog>
#include <optional>

#include "plots/FigureFile.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace chainlab::ui {

enum class FigureUnit { Pixels, Centimetres, Inches };

class FigureExportDialog : public QDialog {
    Q_OBJECT
  public:
    // Starts from the remembered size (or 1200 × 800 px at 96 dpi).
    explicit FigureExportDialog(QWidget* parent = nullptr);

    FigureSize figureSize() const;
    void setFigureSize(const FigureSize& size);
    FigureUnit unit() const;
    void setUnit(FigureUnit unit);  // converts the width and height shown
    // Width and height in the unit shown (for tests and the keyboard).
    void setShownSize(double width, double height);
    QString summary() const;  // e.g. "1200 × 800 px at 300 dpi = 10.16 × 6.773 cm"

    // Remembers the size and unit (QSettings) when accepted.
    void accept() override;

    static FigureSize remembered();
    // The resolutions offered.
    static constexpr int kMinDpi = 36, kMaxDpi = 2400;
    // The dialog, modal: the chosen size, or nothing when cancelled.
    static std::optional<FigureSize> ask(QWidget* parent, const QString& title);

  private:
    void updateSummary();
    double pixelsPerUnit() const;

    QDoubleSpinBox* width_;
    QDoubleSpinBox* height_;
    QComboBox* unit_;
    QSpinBox* dpi_;
    QLabel* summary_;
    FigureUnit shownUnit_ = FigureUnit::Pixels;
};

}  // namespace chainlab::ui

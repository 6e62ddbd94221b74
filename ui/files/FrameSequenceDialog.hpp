// Export → Frame sequence…: the folder, the range of τ within the stored trace and the number of
// frames (or as many as the replay shows at its speed, 30 a second). What is wrong is shown at
// the dialog's foot, naming the field, and the dialog stays open. The frames' size and dpi are
// asked next, in the figures' dialog (FigureExportDialog).
#pragma once

#include <QDialog>

#include "FrameSequence.hpp"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace chainlab::ui {

class ChainView;

class FrameSequenceDialog : public QDialog {
    Q_OBJECT
  public:
    // Starts at the replay's τ to the end of the trace, at the replay's rate.
    FrameSequenceDialog(const ChainView& view, QWidget* parent = nullptr);

    // The sequence entered (its size is FigureSize's default until set by the caller).
    FrameSequence sequence() const;
    void setFolder(const QString& folder);
    void setRange(double tauFrom, double tauTo);
    void setFrames(int frames);
    // As many frames as the replay shows from From τ to To τ at its speed, 30 a second.
    int framesAtReplayRate() const;
    QString problem() const;  // the foot's message, empty when none

    // Refused, with the reason at the foot, while the entries cannot be written.
    void accept() override;

    // The whole of Export → Frame sequence…: this dialog, the frames' size and dpi, then the
    // frames written behind a progress dialog whose Cancel leaves the folder as it was; a
    // failure in a message box. What was written, for the status bar (empty when nothing was).
    static QString exportFromView(ChainView& view, QWidget* parent);

  private:
    void updateSummary();

    const ChainView& view_;
    QLineEdit* folder_;
    QDoubleSpinBox* from_;
    QDoubleSpinBox* to_;
    QSpinBox* frames_;
    QLabel* summary_;
    QLabel* problem_;
};

}  // namespace chainlab::ui

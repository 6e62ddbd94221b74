#include "FrameSequenceDialog.hpp"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "FigureExportDialog.hpp"
#include "chainview/ChainView.hpp"

namespace chainlab::ui {

namespace {

// A replay's frames per second of wall time: the view's replay timer.
constexpr double kReplayFramesPerSecond = 30.0;

// A form row's field with a button at its right.
QWidget* fieldWithButton(QWidget* field, QPushButton* button) {
    auto* row = new QWidget;
    auto* line = new QHBoxLayout(row);
    line->setContentsMargins(0, 0, 0, 0);
    line->addWidget(field, 1);
    line->addWidget(button);
    return row;
}

}  // namespace

FrameSequenceDialog::FrameSequenceDialog(const ChainView& view, QWidget* parent)
    : QDialog(parent), view_(view) {
    setWindowTitle(tr("Export frame sequence"));
    auto* form = new QFormLayout;
    folder_ = new QLineEdit;
    folder_->setObjectName(QStringLiteral("sequenceFolder"));
    auto* choose = new QPushButton(tr("Choose…"));
    choose->setObjectName(QStringLiteral("sequenceChooseFolder"));
    form->addRow(tr("Folder"), fieldWithButton(folder_, choose));
    from_ = new QDoubleSpinBox;
    to_ = new QDoubleSpinBox;
    from_->setObjectName(QStringLiteral("sequenceFrom"));
    to_->setObjectName(QStringLiteral("sequenceTo"));
    for (QDoubleSpinBox* box : {from_, to_}) {
        box->setDecimals(3);
        box->setRange(view.replayFirstTau(), view.replayLastTau());
        box->setToolTip(tr("Within the stored trace, τ = %1 to %2")
                            .arg(view.replayFirstTau(), 0, 'g', 8)
                            .arg(view.replayLastTau(), 0, 'g', 8));
    }
    form->addRow(tr("From τ"), from_);
    form->addRow(tr("To τ"), to_);
    frames_ = new QSpinBox;
    frames_->setObjectName(QStringLiteral("sequenceFrames"));
    frames_->setRange(1, kMaxSequenceFrames);
    auto* atRate = new QPushButton(tr("At the replay's rate"));
    atRate->setObjectName(QStringLiteral("sequenceAtReplayRate"));
    atRate->setToolTip(tr("As many frames as the replay shows at its speed, %1 a second")
                           .arg(kReplayFramesPerSecond));
    form->addRow(tr("Frame count"), fieldWithButton(frames_, atRate));
    summary_ = new QLabel;
    summary_->setObjectName(QStringLiteral("sequenceSummary"));
    summary_->setWordWrap(true);
    form->addRow(summary_);
    problem_ = new QLabel;
    problem_->setObjectName(QStringLiteral("sequenceProblem"));
    problem_->setStyleSheet(QStringLiteral("color: #c0392b;"));
    problem_->setWordWrap(true);
    problem_->hide();
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &FrameSequenceDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(problem_);
    layout->addWidget(buttons);

    connect(choose, &QPushButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Export frames to"), folder_->text());
        if (!dir.isEmpty()) folder_->setText(dir);
    });
    connect(atRate, &QPushButton::clicked, this, [this] { setFrames(framesAtReplayRate()); });
    for (QDoubleSpinBox* box : {from_, to_})
        connect(box, &QDoubleSpinBox::valueChanged, this, &FrameSequenceDialog::updateSummary);
    connect(frames_, &QSpinBox::valueChanged, this, &FrameSequenceDialog::updateSummary);

    setRange(view.replayTau(), view.replayLastTau());
    setFrames(framesAtReplayRate());
}

FrameSequence FrameSequenceDialog::sequence() const {
    FrameSequence s;
    s.folder = folder_->text().trimmed();
    s.tauFrom = from_->value();
    s.tauTo = to_->value();
    s.frames = frames_->value();
    return s;
}

void FrameSequenceDialog::setFolder(const QString& folder) {
    folder_->setText(folder);
}

void FrameSequenceDialog::setRange(double tauFrom, double tauTo) {
    from_->setValue(tauFrom);
    to_->setValue(tauTo);
}

void FrameSequenceDialog::setFrames(int frames) {
    frames_->setValue(frames);
}

int FrameSequenceDialog::framesAtReplayRate() const {
    const double seconds = (to_->value() - from_->value()) / view_.replaySpeed();
    const double frames = std::floor(seconds * kReplayFramesPerSecond) + 1.0;
    return static_cast<int>(std::clamp(frames, 1.0, double{kMaxSequenceFrames}));
}

QString FrameSequenceDialog::problem() const {
    return problem_->isHidden() ? QString() : problem_->text();
}

void FrameSequenceDialog::updateSummary() {
    const FrameSequence s = sequence();
    const double step = s.frames > 1 ? (s.tauTo - s.tauFrom) / (s.frames - 1) : 0.0;
    summary_->setText(tr("Δτ = %1 between frames; %2 s at %3 frames a second")
                          .arg(step, 0, 'g', 4)
                          .arg(s.frames / kReplayFramesPerSecond, 0, 'f', 1)
                          .arg(kReplayFramesPerSecond));
}

void FrameSequenceDialog::accept() {
    const QString problem = frameSequenceProblem(sequence(), view_);
    problem_->setText(problem);
    problem_->setVisible(!problem.isEmpty());
    if (problem.isEmpty()) QDialog::accept();
}

QString FrameSequenceDialog::exportFromView(ChainView& view, QWidget* parent) {
    if (!view.hasReplaySource()) return QString();
    FrameSequenceDialog dialog(view, parent);
    if (dialog.exec() != QDialog::Accepted) return QString();
    FrameSequence sequence = dialog.sequence();
    const std::optional<FigureSize> size =
        FigureExportDialog::ask(parent, tr("Size of each frame"));
    if (!size) return QString();
    sequence.size = *size;
    QProgressDialog progress(tr("Writing %1 frames…").arg(sequence.frames), tr("Cancel"), 0,
                             sequence.frames, parent);
    progress.setObjectName(QStringLiteral("sequenceProgress"));
    progress.setWindowTitle(tr("Export frame sequence"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(500);
    QStringList written;
    QString error;
    const SequenceOutcome outcome = exportFrameSequence(
        view, sequence,
        [&progress](int done, int) {
            progress.setValue(done);
            QCoreApplication::processEvents();
            return !progress.wasCanceled();
        },
        &written, &error);
    progress.reset();
    switch (outcome) {
        case SequenceOutcome::Written:
            return tr("Wrote %1 frames %2 … %3 to %4")
                .arg(written.size())
                .arg(QFileInfo(written.front()).fileName(), QFileInfo(written.back()).fileName(),
                     sequence.folder);
        case SequenceOutcome::Cancelled:
            return tr("Frame sequence cancelled; no frame kept");
        case SequenceOutcome::Failed:
            QMessageBox::warning(parent, tr("Export frame sequence"), error);
            break;
    }
    return QString();
}

}  // namespace chainlab::ui

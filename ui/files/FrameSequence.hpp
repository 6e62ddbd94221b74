// The chain view's replay exported as numbered PNG frames: `frames` pictures of the stored
// trace at τ evenly from `tauFrom` to `tauTo`, each of the chosen size and resolution, written
// atomically into one folder under a name pattern no file there has yet, so nothing is ever
// overwritten. The pictures come from the stored trace (ChainView::renderReplay); nothing is
// integrated.
#pragma once

#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

#include "plots/FigureFile.hpp"

namespace chainlab::ui {

class ChainView;

constexpr int kMaxSequenceFrames = 10000;

struct FrameSequence {
    QString folder;
    double tauFrom = 0.0;
    double tauTo = 0.0;
    int frames = 2;
    FigureSize size;
    QString stem = QStringLiteral("chain-frame");  // frames stem-00000.png, stem-00001.png, …
};

// The frames' τ: evenly from tauFrom to tauTo, both included (tauFrom alone for one frame).
std::vector<double> sequenceTaus(const FrameSequence& sequence);

// What is wrong with the sequence for the view's stored trace, naming the field ("Frame count:
// must be between 1 and 10000", "Folder: not writable: /x", "From τ: …"); empty when it can be
// written.
QString frameSequenceProblem(const FrameSequence& sequence, const ChainView& view);

// The files' name pattern in `folder`: "<stem>-%1.png" with the frame number in five digits,
// or, when a file of that pattern is there already, "<stem>-2-%1.png", "<stem>-3-%1.png", …,
// the first no file there matches.
QString freshFramePattern(const QString& folder, const QString& stem);

enum class SequenceOutcome { Written, Cancelled, Failed };

// Writes the frames. `progress(done, total)` is called before each frame and after the last;
// it returns false to cancel. Cancelled or failed, the frames written so far are removed again:
// the folder is as it was. `written` gets the files' paths when they are all written.
SequenceOutcome exportFrameSequence(ChainView& view, const FrameSequence& sequence,
                                    const std::function<bool(int done, int total)>& progress,
                                    QStringList* written, QString* error);

}  // namespace chainlab::ui

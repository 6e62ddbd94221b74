#include "FrameSequence.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryFile>
#include <algorithm>
#include <cmath>

#include "Exporter.hpp"
#include "PngFile.hpp"
#include "chainview/ChainView.hpp"

namespace chainlab::ui {

namespace {

constexpr int kFrameNumberDigits = 5;

QString frameName(const QString& pattern, int index) {
    return pattern.arg(index, kFrameNumberDigits, 10, QChar('0'));
}

QString tauText(double tau) {
    return QString::number(tau, 'g', 8);
}

}  // namespace

std::vector<double> sequenceTaus(const FrameSequence& sequence) {
    std::vector<double> taus;
    if (sequence.frames < 1) return taus;
    taus.reserve(static_cast<std::size_t>(sequence.frames));
    const double span = sequence.tauTo - sequence.tauFrom;
    for (int k = 0; k < sequence.frames; ++k)
        taus.push_back(sequence.frames == 1 ? sequence.tauFrom
                                            : sequence.tauFrom + span * k / (sequence.frames - 1));
    return taus;
}

QString frameSequenceProblem(const FrameSequence& sequence, const ChainView& view) {
    if (!view.hasReplaySource())
        return QStringLiteral("Trace: there is no stored trace to export (run first)");
    if (sequence.frames < 1 || sequence.frames > kMaxSequenceFrames)
        return QStringLiteral("Frame count: must be between 1 and %1 (not %2)")
            .arg(kMaxSequenceFrames)
            .arg(sequence.frames);
    const double first = view.replayFirstTau(), last = view.replayLastTau();
    // The dialog's values are the stored range's, rounded to its decimals.
    const double slack = 1e-6 * std::max(1.0, std::abs(last));
    const auto outside = [&](double tau) {
        return !std::isfinite(tau) || tau < first - slack || tau > last + slack;
    };
    const QString range = QStringLiteral("%1 to %2").arg(tauText(first), tauText(last));
    if (outside(sequence.tauFrom))
        return QStringLiteral("From τ: %1 is outside the stored trace (τ = %2)")
            .arg(tauText(sequence.tauFrom), range);
    if (outside(sequence.tauTo))
        return QStringLiteral("To τ: %1 is outside the stored trace (τ = %2)")
            .arg(tauText(sequence.tauTo), range);
    if (sequence.tauTo < sequence.tauFrom)
        return QStringLiteral("To τ: %1 is before From τ = %2")
            .arg(tauText(sequence.tauTo), tauText(sequence.tauFrom));
    if (const QString problem = chainViewSizeProblem(sequence.size); !problem.isEmpty())
        return problem;
    if (sequence.stem.isEmpty() ||
        sequence.stem.contains(QRegularExpression(QStringLiteral("[/\\\\:*?\"<>|%]"))))
        return QStringLiteral("Name: \"%1\" cannot start a file name").arg(sequence.stem);
    if (sequence.folder.isEmpty()) return QStringLiteral("Folder: none chosen");
    const QFileInfo folder(sequence.folder);
    if (!folder.exists()) return QStringLiteral("Folder: does not exist: %1").arg(sequence.folder);
    if (!folder.isDir()) return QStringLiteral("Folder: not a folder: %1").arg(sequence.folder);
    // Tried, not judged from the permission bits (which say nothing for root or on a read-only
    // mount).
    QTemporaryFile probe(QDir(sequence.folder).filePath(QStringLiteral(".chainlab-probe-XXXXXX")));
    if (!probe.open()) return QStringLiteral("Folder: not writable: %1").arg(sequence.folder);
    return QString();
}

QString freshFramePattern(const QString& folder, const QString& stem) {
    const QStringList names = QDir(folder).entryList(QDir::Files | QDir::Hidden);
    for (int copy = 1;; ++copy) {
        const QString prefix =
            copy == 1 ? stem + QLatin1Char('-') : QStringLiteral("%1-%2-").arg(stem).arg(copy);
        const QRegularExpression taken(QRegularExpression::anchoredPattern(
            QRegularExpression::escape(prefix) + QStringLiteral("\\d+\\.png")));
        bool used = false;
        for (const QString& name : names)
            if (taken.match(name).hasMatch()) {
                used = true;
                break;
            }
        if (!used) return prefix + QStringLiteral("%1.png");
    }
}

SequenceOutcome exportFrameSequence(ChainView& view, const FrameSequence& sequence,
                                    const std::function<bool(int done, int total)>& progress,
                                    QStringList* written, QString* error) {
    if (const QString problem = frameSequenceProblem(sequence, view); !problem.isEmpty()) {
        if (error) *error = problem;
        return SequenceOutcome::Failed;
    }
    const QDir folder(sequence.folder);
    const QString pattern = freshFramePattern(sequence.folder, sequence.stem);
    QStringList paths;
    bool cancelled = false;
    QString problem;
    const bool drawn = view.renderReplay(
        sequenceTaus(sequence), QSize(sequence.size.width, sequence.size.height), sequence.size.dpi,
        [&](std::size_t index, const QImage& image) {
            const int k = static_cast<int>(index);
            if (progress && !progress(k, sequence.frames)) {
                cancelled = true;
                return false;
            }
            const QString path = folder.filePath(frameName(pattern, k));
            if (!writePngAtomically(image, path, &problem)) {
                problem = QStringLiteral("Frame %1 (%2): %3").arg(k).arg(path, problem);
                return false;
            }
            paths << path;
            return true;
        },
        &problem);
    const bool complete = drawn && !cancelled && paths.size() == sequence.frames;
    if (complete && progress && !progress(sequence.frames, sequence.frames)) cancelled = true;
    if (!complete || cancelled) {
        // A part of a sequence is no sequence: the folder is left as it was.
        for (const QString& path : paths) QFile::remove(path);
        if (cancelled) return SequenceOutcome::Cancelled;
        if (error) *error = problem;
        return SequenceOutcome::Failed;
    }
    if (written) *written = paths;
    return SequenceOutcome::Written;
}

}  // namespace chainlab::ui

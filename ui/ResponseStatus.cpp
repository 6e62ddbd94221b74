#include "ResponseStatus.hpp"

#include "chainlab/response.hpp"

namespace chainlab::ui {

namespace {
const char* kHelp = QT_TRANSLATE_NOOP(
    "ResponseStatus",
    "Response class of the steady window (the last K periods): its stroboscopic points, one per "
    "period T, classified as period-p when each returns to within the tolerance after p "
    "periods, not settled while they still contract, quasi-periodic when they do not");
}

ResponseStatus::ResponseStatus(QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("responseLabel"));
    setMinimumWidth(150);
    showAnalysis(nullptr);
}

void ResponseStatus::showAnalysis(const AnalysisResult* result) {
    if (shownOnce_ && result == shown_) return;
    shownOnce_ = true;
    shown_ = result;
    const QString help = tr(kHelp);
    if (!result || !result->summary.valid) {
        setText(tr("response: –"));
        setToolTip(help);
        return;
    }
    const ResponseClassification& c = result->summary.response;
    setText(tr("response: %1").arg(QString::fromStdString(responseLabel(c))));
    QString detail = tr("mismatch %1 (tolerance %2, relative to the amplitude scale A = %3)")
                         .arg(c.mismatch, 0, 'g', 3)
                         .arg(c.tolerance, 0, 'g', 3)
                         .arg(c.scale, 0, 'g', 4);
    if (c.kind == ResponseKind::NotSettled || c.kind == ResponseKind::QuasiPeriodic)
        detail += tr("; contraction %1").arg(c.contraction, 0, 'g', 3);
    setToolTip(QStringLiteral("%1\n\n%2 over τ ∈ [%3, %4]")
                   .arg(help, detail)
                   .arg(result->tauFrom, 0, 'f', 1)
                   .arg(result->tauTo, 0, 'f', 1));
}

}  // namespace chainlab::ui

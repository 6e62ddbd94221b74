#include "ResponseStatus.hpp"

#include "chainlab/analyse/response.hpp"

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

void ResponseStatus::showAnalysis(const AnalysisResult* result,
                                  std::optional<double> largestExponent) {
    if (shownOnce_ && result == shown_ && largestExponent == shownExponent_) return;
    shownOnce_ = true;
    shown_ = result;
    shownExponent_ = largestExponent;
    const QString help = tr(kHelp);
    if (!result || !result->summary.valid) {
        setText(tr("response: –"));
        setToolTip(help);
        return;
    }
    ResponseClassification c = result->summary.response;
    if (largestExponent) applyLargestLyapunov(c, *largestExponent);
    setText(tr("response: %1").arg(QString::fromStdString(responseLabel(c))));
    QString detail = tr("mismatch %1 (tolerance %2, relative to the amplitude scale A = %3)")
                         .arg(c.mismatch, 0, 'g', 3)
                         .arg(c.tolerance, 0, 'g', 3)
                         .arg(c.scale, 0, 'g', 4);
    if (c.kind != ResponseKind::Periodic)
        detail += tr("; contraction %1").arg(c.contraction, 0, 'g', 3);
    if (c.largestLyapunov)
        detail += tr("; largest Lyapunov exponent λ₁ = %1 τ⁻¹ (Lyapunov tab)")
                      .arg(*c.largestLyapunov, 0, 'g', 3);
    setToolTip(QStringLiteral("%1\n\n%2 over τ ∈ [%3, %4]")
                   .arg(help, detail)
                   .arg(result->tauFrom, 0, 'f', 1)
                   .arg(result->tauTo, 0, 'f', 1));
}

}  // namespace chainlab::ui

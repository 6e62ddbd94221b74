// The Bifurcation dock's files: its session document (form, base scenario, result) and the
// exports and loading of results.
#include "BifurcationDock.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include "DockForm.hpp"
#include "FigureExportDialog.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"

namespace chainlab::ui {

nlohmann::json BifurcationDock::formToJson() const {
    return {{"parameter", parameter_->currentData().toString().toStdString()},
            {"from", from_->value()},
            {"to", to_->value()},
            {"spacing", spacing_->currentData().toString().toStdString()},
            {"step", step_->value()},
            {"count", count_->value()},
            {"direction", direction_->currentData().toString().toStdString()},
            {"oscillators", oscillators_->text().toStdString()},
            {"transient_periods", transient_->value()},
            {"points", points_->value()},
            {"phase", phase_->value()}};
}

void BifurcationDock::formFromJson(const nlohmann::json& form) {
    if (!form.is_object()) return;
    auto number = [&](const char* key, auto* box) {
        if (form.contains(key) && form[key].is_number()) box->setValue(form[key].get<double>());
    };
    auto choice = [&](const char* key, QComboBox* box) {
        if (!form.contains(key) || !form[key].is_string()) return;
        const int k = box->findData(QString::fromStdString(form[key].get<std::string>()));
        if (k >= 0) box->setCurrentIndex(k);
    };
    choice("parameter", parameter_);
    number("from", from_);
    number("to", to_);
    choice("spacing", spacing_);
    number("step", step_);
    if (form.contains("count") && form["count"].is_number_integer())
        count_->setValue(form["count"].get<int>());
    choice("direction", direction_);
    if (form.contains("oscillators") && form["oscillators"].is_string())
        oscillators_->setText(QString::fromStdString(form["oscillators"].get<std::string>()));
    if (form.contains("transient_periods") && form["transient_periods"].is_number_integer())
        transient_->setValue(form["transient_periods"].get<int>());
    if (form.contains("points") && form["points"].is_number_integer())
        points_->setValue(form["points"].get<int>());
    number("phase", phase_);
}

nlohmann::json BifurcationDock::toJson() const {
    nlohmann::json j = {{"form", formToJson()}, {"base", scenarioToJson(base_)}};
    const bool any = !result_.upCells.empty() || !result_.downCells.empty();
    j["result"] = any ? bifurcationResultToJson(result_) : nlohmann::json();
    return j;
}

bool BifurcationDock::fromJson(const nlohmann::json& j, QString* error) {
    if (!j.is_object()) {
        if (error) *error = tr("bifurcation state must be an object");
        return false;
    }
    // Everything is read before anything is replaced: a bad part leaves the dock as it was.
    std::optional<Scenario> base;
    if (j.contains("base")) {
        const Parsed<Scenario> b = scenarioFromJson(j["base"]);
        if (!b.ok()) {
            if (error) *error = tr("base: %1").arg(problemLines(b.problems));
            return false;
        }
        base = *b.value;
    }
    std::optional<BifurcationResult> result;
    if (j.contains("result") && !j["result"].is_null()) {
        const Parsed<BifurcationResult> r = bifurcationResultFromJson(j["result"]);
        if (!r.ok()) {
            if (error) *error = problemLines(r.problems);
            return false;
        }
        result = *r.value;
    }
    if (isRunning()) {
        if (error) *error = tr("a bifurcation diagram is being computed");
        return false;
    }
    if (result) setResult(*result);
    if (base) base_ = *base;
    formFromJson(j.value("form", nlohmann::json()));
    return true;
}

bool BifurcationDock::exportCsv(const QString& path, QString* error) const {
    std::string message;
    if (writeFileAtomically(QFile::encodeName(path).toStdString(), bifurcationCsv(result_),
                            &message))
        return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

bool BifurcationDock::exportJson(const QString& path, QString* error) const {
    std::string message;
    if (writeFileAtomically(QFile::encodeName(path).toStdString(),
                            bifurcationResultToJson(result_).dump(1) + "\n", &message))
        return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

bool BifurcationDock::loadJson(const QString& path, QString* error) {
    std::string message;
    const std::optional<std::string> text =
        readTextFile(QFile::encodeName(path).toStdString(), &message);
    if (!text) {
        if (error) *error = QString::fromStdString(message);
        return false;
    }
    return openResult(nlohmann::json::parse(*text, nullptr, false), error);
}

bool BifurcationDock::openResult(const nlohmann::json& j, QString* error) {
    const Parsed<BifurcationResult> r = bifurcationResultFromJson(j);
    if (!r.ok() || isRunning()) {
        if (error)
            *error =
                r.ok() ? tr("a bifurcation diagram is being computed") : problemLines(r.problems);
        return false;
    }
    setResult(*r.value);
    return true;
}

bool BifurcationDock::exportPng(const QString& path, const FigureSize& size) const {
    return exportPlotFigure(*plot_, path, size, nullptr);
}

bool BifurcationDock::exportPdf(const QString& path, const FigureSize& size) const {
    return exportPlotFigure(*plot_, path, size, nullptr);
}

}  // namespace chainlab::ui

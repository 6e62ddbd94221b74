#include "ParameterHistory.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <QUndoCommand>
#include <map>
#include <utility>

#include <nlohmann/json.hpp>

#include "chainlab/files/scenario_json.hpp"

namespace chainlab::ui {

namespace {

using json = nlohmann::json;

QString tr(const char* text) {
    return QCoreApplication::translate("ParameterHistory", text);
}

// The panel's name of a field of the scenario file; the per-link and dimensional tables are one
// field each (an edit of a cell changes one entry of one of their arrays).
struct FieldName {
    std::string key;
    QString label;
};
FieldName fieldOf(const std::string& pointer) {
    static const std::map<std::string, QString> names = {
        {"/chain/n", QStringLiteral("n")},
        {"/chain/uniform/alpha", QStringLiteral("α")},
        {"/chain/uniform/beta", QStringLiteral("β")},
        {"/chain/uniform/gamma", QStringLiteral("γ")},
        {"/chain/dimensional/g", QStringLiteral("g")},
        {"/excitation/a0", QStringLiteral("a0")},
        {"/excitation/Omega", QStringLiteral("Ω")},
        {"/excitation/phase", QStringLiteral("ψ")},
        {"/friction/enabled", tr("dry friction")},
        {"/friction/mu", QStringLiteral("μ")},
        {"/friction/eta", QStringLiteral("η")},
        {"/initial/X0", QStringLiteral("X_i0")},
        {"/initial/V0", QStringLiteral("V_i0")},
        {"/run/tau_end", QStringLiteral("τ_end")},
        {"/run/samples_per_period", tr("samples/period")},
        {"/run/rtol", QStringLiteral("rtol")},
        {"/run/atol", QStringLiteral("atol")},
        {"/run/method", tr("method")},
        {"/analysis/window_periods", tr("window K")},
        {"/view/oscillators", tr("oscillators shown")},
    };
    if (const auto it = names.find(pointer); it != names.end()) return {pointer, it->second};
    for (const char* table : {"/chain/links", "/chain/dimensional"})
        if (pointer.rfind(table, 0) == 0)
            return {table, std::string(table) == "/chain/links" ? tr("per-link coefficients")
                                                                : tr("masses and springs")};
    return {pointer, QString::fromStdString(pointer.substr(pointer.rfind('/') + 1))};
}

// Leaves of a scenario file by JSON pointer; arrays are leaves (one field each).
void flatten(const json& j, const std::string& at, std::map<std::string, json>& out) {
    if (j.is_object()) {
        for (const auto& [name, value] : j.items()) flatten(value, at + "/" + name, out);
        return;
    }
    out[at] = j;
}

QString valueText(const json& value) {
    if (value.is_boolean()) return value.get<bool>() ? tr("on") : tr("off");
    if (value.is_number()) return QString::number(value.get<double>(), 'g', 4);
    if (value.is_string()) return QString::fromStdString(value.get<std::string>());
    if (value.is_array()) {
        QStringList parts;
        for (std::size_t k = 0; k < value.size() && k < 3; ++k) parts << valueText(value[k]);
        if (value.size() > 3) parts << QStringLiteral("…");
        return parts.join(QStringLiteral(", "));
    }
    return QString();
}

constexpr int kParameterCommand = 0x4348;  // one id: only parameter commands merge

}  // namespace

bool sameScenario(const Scenario& a, const Scenario& b) {
    return scenarioToJson(a) == scenarioToJson(b);
}

ScenarioChange describeChange(const Scenario& before, const Scenario& after) {
    std::map<std::string, json> from, to;
    flatten(scenarioToJson(before), std::string(), from);
    flatten(scenarioToJson(after), std::string(), to);
    std::map<std::string, QString> changed;  // field key → label
    std::string lastPointer;
    auto note = [&](const std::string& pointer) {
        const FieldName f = fieldOf(pointer);
        changed[f.key] = f.label;
        lastPointer = pointer;
    };
    for (const auto& [pointer, value] : to) {
        const auto old = from.find(pointer);
        if (old == from.end() || old->second != value) note(pointer);
    }
    for (const auto& [pointer, value] : from)
        if (to.find(pointer) == to.end()) note(pointer);
    changed.erase("/schema");
    if (changed.empty()) return {};
    if (changed.size() == 1) {
        const auto& [key, label] = *changed.begin();
        const auto value = to.find(lastPointer);
        // A table's cell or a removed entry: the field's name alone.
        if (key != lastPointer || value == to.end()) return {key, label};
        if (value->second.is_boolean())
            return {key, label + QLatin1Char(' ') + valueText(value->second)};
        return {key, QStringLiteral("%1 = %2").arg(label, valueText(value->second))};
    }
    QStringList labels;
    for (const auto& [key, label] : changed) labels << label;
    labels.removeDuplicates();
    if (labels.size() > 3) return {std::string(), tr("%1 parameters").arg(labels.size())};
    return {std::string(), labels.join(QStringLiteral(", "))};
}

// One step of the history: from one whole scenario to another.
class ScenarioCommand : public QUndoCommand {
  public:
    ScenarioCommand(ParameterHistory* history, Scenario before, Scenario after, std::string key,
                    const QString& text, bool load)
        : history_(history),
          before_(std::move(before)),
          after_(std::move(after)),
          key_(std::move(key)),
          load_(load) {
        setText(text);
    }

    // The controls already show `after` when the command is pushed; later redos apply it.
    void redo() override {
        if (pushed_) history_->applyFromCommand(after_, load_);
        pushed_ = true;
    }
    void undo() override {
        sealed_ = true;  // an undone (and redone) step is not extended by the next edit
        history_->applyFromCommand(before_, load_);
    }
    int id() const override { return kParameterCommand; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = static_cast<const ScenarioCommand*>(other);
        if (sealed_ || load_ || next->load_ || key_.empty() || next->key_ != key_) return false;
        after_ = next->after_;
        setText(next->text());
        // Dragged back to where it started: no step at all.
        setObsolete(sameScenario(before_, after_));
        return true;
    }

  private:
    ParameterHistory* history_;
    Scenario before_, after_;
    std::string key_;
    bool load_;
    bool pushed_ = false;
    bool sealed_ = false;
};

ParameterHistory::ParameterHistory(Apply apply, QObject* parent)
    : QObject(parent), apply_(std::move(apply)), stack_(this) {}

void ParameterHistory::reset(const Scenario& scenario) {
    stack_.clear();
    current_ = scenario;
}

void ParameterHistory::recordEdit(const Scenario& now) {
    if (applying_) return;
    const ScenarioChange change = describeChange(current_, now);
    Scenario before = std::exchange(current_, now);
    if (change.text.isEmpty()) return;  // nothing the scenario file holds changed
    stack_.push(new ScenarioCommand(this, std::move(before), now, change.key, change.text, false));
}

void ParameterHistory::recordLoad(const Scenario& now, const QString& what) {
    if (applying_) return;
    Scenario before = std::exchange(current_, now);
    stack_.push(new ScenarioCommand(this, std::move(before), now, std::string(),
                                    tr("open %1").arg(what), true));
}

void ParameterHistory::applyFromCommand(const Scenario& scenario, bool load) {
    applying_ = true;
    current_ = scenario;
    apply_(scenario, load);
    applying_ = false;
}

}  // namespace chainlab::ui

// Undo and redo of the scenario's parameters: every edit in the parameter panel (and the chain
// view's friction toggle, which edits through it) is one command on a QUndoStack, consecutive
// edits of one field (a slider drag, typing a number) merge into one, and a loaded scenario
// (preset, session, scenario file, a dock's point) is one command whose undo brings back the
// scenario before it. Commands hold whole scenarios, so an undo restores every value exactly.
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>
#include <string>

#include "chainlab/model/model.hpp"

namespace chainlab::ui {

// The field an edit changed, for the command's text ("Ω = 2.074") and for merging.
struct ScenarioChange {
    std::string key;  // one field ("/excitation/Omega"); empty when several changed
    QString text;     // e.g. "Ω = 2.074", "dry friction on", "α, β"
};
// What differs between two scenarios, named as in the parameter panel. Numbers with 4
// significant digits (UI.md).
ScenarioChange describeChange(const Scenario& before, const Scenario& after);
bool sameScenario(const Scenario& a, const Scenario& b);

class ParameterHistory : public QObject {
    Q_OBJECT
  public:
    // apply(scenario, load) shows a scenario from the history in every control and runs it:
    // load is true for the commands of a loaded scenario (a fresh run, as the load did).
    using Apply = std::function<void(const Scenario& scenario, bool load)>;
    explicit ParameterHistory(Apply apply, QObject* parent = nullptr);

    QUndoStack* stack() { return &stack_; }
    // Forgets every command; `scenario` is what the controls show now.
    void reset(const Scenario& scenario);
    // The panel's scenario after a user edit. Ignored while a command applies its scenario.
    void recordEdit(const Scenario& now);
    // A scenario that replaced the current one; `what` names it ("preset fig6b").
    void recordLoad(const Scenario& now, const QString& what);
    const Scenario& current() const { return current_; }

  private:
    friend class ScenarioCommand;
    void applyFromCommand(const Scenario& scenario, bool load);

    Apply apply_;
    QUndoStack stack_;
    Scenario current_;
    bool applying_ = false;
};

}  // namespace chainlab::ui

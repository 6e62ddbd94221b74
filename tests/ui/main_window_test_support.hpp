// The main window as the GUI tests open it: no autosave, no restored layout, no confirmation
// dialogs, so that a test sees only what it did; and a live run waited for to its end.
#pragma once

#include <QtTest>

#include "MainWindow.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui::testing {

inline MainWindow::Options quietWindowOptions() {
    MainWindow::Options o;
    o.autosave = false;
    o.restoreLayout = false;
    o.confirmations = false;
    return o;
}

// Opens `s` and runs it live; false if the run has not finished within two minutes.
inline bool runToEnd(MainWindow& w, const Scenario& s) {
    w.openScenario(s);
    w.controller().run();
    return QTest::qWaitFor(
        [&] { return w.controller().state() == SimulationController::State::Finished; }, 120000);
}

}  // namespace chainlab::ui::testing

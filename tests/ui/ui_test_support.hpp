// Shared set-up of the GUI tests: an isolated settings/data location, a preset directory with a
// known scenario, and the house font.
#pragma once

#include <QApplication>
#include <QDir>
#include <QFontDatabase>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <string>

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui::testing {

// The basic data set (Eqs. 33–34), n = 3, short enough for a test.
inline Scenario testScenario(double tauEnd = 300.0) {
    Scenario s = basicScenario(3);
    s.title = "Test basic set";
    s.note = "The basic data set of Eqs. 33-34 with Omega at the anti-phase prediction.";
    s.figure = "6b";
    s.run.tauEnd = tauEnd;
    s.run.samplesPerPeriod = 64;
    return s;
}

inline void writePreset(const QString& dir, const QString& name, const Scenario& s) {
    writeFileAtomically(QDir(dir).filePath(name + ".json").toStdString(),
                        scenarioToJson(s).dump(2));
}

inline void isolate() {
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("ChainLabTest"));
    QApplication::setApplicationName(QStringLiteral("chainlab-test"));
    if (QFontDatabase::families().contains(QStringLiteral("DejaVu Sans"))) {
        QFont f(QStringLiteral("DejaVu Sans"));
        f.setPointSizeF(9.5);
        QApplication::setFont(f);
    }
}

}  // namespace chainlab::ui::testing

// Why a run of the simulation worker stopped: what the controller turns into its state (a run
// that reached its target is finished or, after a single step, paused) and the status bar shows.
#pragma once

#include <QMetaType>
#include <QString>

namespace chainlab::ui {

enum class StopReason {
    Finished,   // reached the τ it was asked to run to
    Paused,     // a pause request, taken between slices
    Cancelled,  // the worker was told to stop (the window closing)
    Restarted,  // superseded by a newer run (reset, a new scenario, an edit that restarts)
    Failed,     // the integrator failed (the message says why)
};

QString stopReasonText(StopReason reason);

}  // namespace chainlab::ui

Q_DECLARE_METATYPE(chainlab::ui::StopReason)

#include "StopReason.hpp"

#include <QCoreApplication>

namespace chainlab::ui {

QString stopReasonText(StopReason reason) {
    switch (reason) {
        case StopReason::Finished:
            return QCoreApplication::translate("StopReason", "finished");
        case StopReason::Paused:
            return QCoreApplication::translate("StopReason", "paused");
        case StopReason::Cancelled:
            return QCoreApplication::translate("StopReason", "cancelled");
        case StopReason::Restarted:
            return QCoreApplication::translate("StopReason", "restarted");
        case StopReason::Failed:
            return QCoreApplication::translate("StopReason", "failed");
    }
    return QString();
}

}  // namespace chainlab::ui

#include "Autosave.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include "chainlab/files/atomic_file.hpp"

namespace chainlab::ui {

Autosave::Autosave(const QString& directory, QObject* parent)
    : QObject(parent),
      directory_(directory.isEmpty()
                     ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)
                     : directory) {
    QDir().mkpath(directory_);
    const QString recovered = QDir(directory_).filePath(QStringLiteral("recovered.chainlab"));
    if (QFile::exists(markerPath()) && QFile::exists(autosavePath())) {
        // Unclean exit: keep its autosave aside, so the next autosave cannot overwrite it.
        QFile::remove(recovered);
        if (QFile::rename(autosavePath(), recovered)) {
            recoveryPath_ = recovered;
            recoveryTime_ = QFileInfo(recovered).lastModified();
        }
    } else if (QFile::exists(recovered)) {
        // Offered before and neither restored nor discarded (e.g. closed at once): offer again.
        recoveryPath_ = recovered;
        recoveryTime_ = QFileInfo(recovered).lastModified();
    }
    connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
}

Autosave::~Autosave() = default;

QString Autosave::autosavePath() const {
    return QDir(directory_).filePath(QStringLiteral("autosave.chainlab"));
}

QString Autosave::markerPath() const {
    return QDir(directory_).filePath(QStringLiteral("running.marker"));
}

void Autosave::discardRecovery() {
    if (!recoveryPath_.isEmpty()) QFile::remove(recoveryPath_);
    recoveryPath_.clear();
}

void Autosave::begin(std::function<std::string()> snapshot, int intervalMs) {
    snapshot_ = std::move(snapshot);
    active_ = true;
    const std::string marker = std::to_string(QCoreApplication::applicationPid()) + "\n";
    writeFileAtomically(QFile::encodeName(markerPath()).toStdString(), marker);
    timer_.start(intervalMs);
}

bool Autosave::saveNow() {
    if (!active_ || !snapshot_) return false;
    return writeFileAtomically(QFile::encodeName(autosavePath()).toStdString(), snapshot_());
}

void Autosave::endCleanly() {
    timer_.stop();
    active_ = false;
    QFile::remove(autosavePath());
    QFile::remove(markerPath());
}

}  // namespace chainlab::ui

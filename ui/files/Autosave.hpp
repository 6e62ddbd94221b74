// Crash recovery. While the window is open a marker file exists and the session is saved every
// minute (atomically) to the application data directory; a clean exit removes both. Found at
// start, the marker means the last exit was unclean: its autosave is set aside as the recovery
// file and offered to the user.
#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <string>

namespace chainlab::ui {

class Autosave : public QObject {
    Q_OBJECT
  public:
    // directory: empty for QStandardPaths::AppDataLocation.
    explicit Autosave(const QString& directory = QString(), QObject* parent = nullptr);
    ~Autosave() override;

    bool recoveryAvailable() const { return !recoveryPath_.isEmpty(); }
    QString recoveryPath() const { return recoveryPath_; }
    QDateTime recoveryTime() const { return recoveryTime_; }
    void discardRecovery();

    // Starts autosaving the snapshot (the session text) every intervalMs; writes the marker.
    void begin(std::function<std::string()> snapshot, int intervalMs = 60000);
    bool saveNow();
    // A clean exit: removes the marker and the autosave.
    void endCleanly();

    QString directory() const { return directory_; }
    QString autosavePath() const;
    QString markerPath() const;

  private:
    QString directory_;
    QString recoveryPath_;
    QDateTime recoveryTime_;
    QTimer timer_;
    std::function<std::string()> snapshot_;
    bool active_ = false;
};

}  // namespace chainlab::ui

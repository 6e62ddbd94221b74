// The chain view's offscreen renderer on a thread of its own: the thread owns the windowless GL
// host (its context is current there only) and draws each posted geometry into a QImage that
// it hands back by frameReady(); the GUI thread only blits. Posts coalesce (the newest one
// wins), so a slow renderer drops frames instead of queueing them. Exports and tests draw
// synchronously through the same host (renderNow), so their pixels are the live picture's.
#pragma once

#include <QImage>
#include <QObject>
#include <QSize>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "ChainScene.hpp"
#include "OffscreenGlHost.hpp"

namespace chainlab::ui {

class ChainRenderThread : public QObject {
    Q_OBJECT
  public:
    explicit ChainRenderThread(OffscreenApi api, QObject* parent = nullptr);
    ~ChainRenderThread() override;
    ChainRenderThread(const ChainRenderThread&) = delete;
    ChainRenderThread& operator=(const ChainRenderThread&) = delete;

    // Draws the geometry at devicePixels on the render thread; frameReady(image, serial) when
    // done, unless a newer post replaced it first.
    void post(ChainGeometry geometry, const QSize& devicePixels, double dpr, quint64 serial);
    // Draws it now and waits for the picture (null when the host cannot draw).
    QImage renderNow(const ChainGeometry& geometry, const QSize& devicePixels, double dpr);
    // Runs f with the host (null when its API is not built) on the render thread and waits.
    void call(const std::function<void(OffscreenGlHost*)>& f);

  signals:
    // Emitted on the render thread: receivers in the GUI thread get it queued.
    void frameReady(QImage image, quint64 serial);

  private:
    struct Job {
        ChainGeometry geometry;
        QSize devicePixels;
        double dpr = 1.0;
        quint64 serial = 0;
    };
    void loop();
    OffscreenGlHost* host();

    OffscreenApi api_;
    std::unique_ptr<OffscreenGlHost> host_;  // made, used and destroyed on the render thread
    bool hostMade_ = false;
    std::mutex callMutex_, mutex_;
    std::condition_variable wake_, done_;
    std::optional<Job> pending_;
    std::function<void()> call_;
    bool callDone_ = false;
    bool quit_ = false;
    std::thread thread_;
};

}  // namespace chainlab::ui

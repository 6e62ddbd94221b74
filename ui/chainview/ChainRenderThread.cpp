#include "ChainRenderThread.hpp"

#include "BackgroundPriority.hpp"

namespace chainlab::ui {

ChainRenderThread::ChainRenderThread(OffscreenApi api, QObject* parent)
    : QObject(parent), api_(api), thread_([this] { loop(); }) {}

ChainRenderThread::~ChainRenderThread() {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

OffscreenGlHost* ChainRenderThread::host() {
    if (!hostMade_) host_ = makeOffscreenHost(api_);
    hostMade_ = true;
    return host_.get();
}

void ChainRenderThread::post(ChainGeometry geometry, const QSize& devicePixels, double dpr,
                             quint64 serial) {
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        pending_ = Job{std::move(geometry), devicePixels, dpr, serial};
    }
    wake_.notify_all();
}

void ChainRenderThread::call(const std::function<void(OffscreenGlHost*)>& f) {
    const std::lock_guard<std::mutex> one(callMutex_);  // one synchronous call at a time
    std::unique_lock<std::mutex> lock(mutex_);
    call_ = [this, &f] { f(host()); };
    callDone_ = false;
    wake_.notify_all();
    done_.wait(lock, [&] { return callDone_; });
}

QImage ChainRenderThread::renderNow(const ChainGeometry& geometry, const QSize& devicePixels,
                                    double dpr) {
    QImage image;
    call([&](OffscreenGlHost* h) {
        if (h) image = h->render(geometry, devicePixels, dpr);
    });
    return image;
}

void ChainRenderThread::loop() {
    lowerThreadPriority(BackgroundWork::Render);  // before the context starts llvmpipe's threads
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
        wake_.wait(lock, [&] { return quit_ || pending_ || call_; });
        if (quit_) break;
        if (call_) {
            const std::function<void()> f = std::move(call_);
            lock.unlock();
            f();
            lock.lock();
            call_ = nullptr;
            callDone_ = true;
            done_.notify_all();
            continue;
        }
        const Job job = std::move(*pending_);
        pending_.reset();
        lock.unlock();
        OffscreenGlHost* h = host();
        QImage image = h ? h->render(job.geometry, job.devicePixels, job.dpr) : QImage();
        emit frameReady(std::move(image), job.serial);
        lock.lock();
    }
    lock.unlock();
    host_.reset();  // the context goes on the thread it was current on
}

}  // namespace chainlab::ui

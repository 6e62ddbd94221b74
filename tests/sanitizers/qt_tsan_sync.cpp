// Preloaded into the TSan runs of the GUI tests (LD_PRELOAD, see CMakeLists.txt): tells
// ThreadSanitizer about the one synchronisation of Qt it cannot see, the hand-off of a queued
// call (a queued signal or QMetaObject::invokeMethod) from the posting thread to the thread
// that runs it.
//
// Qt is not built with TSan and its QMutex is a bare futex, so the lock of the receiving
// thread's posted-event list is invisible: every object handed over by a queued signal (a
// TraceChunk, a Scenario captured by a lambda) would be reported as a race between its
// construction in one thread and its use in the other. This shim adds exactly that edge and
// nothing else:
//   release: QCoreApplication::postEvent wakes the receiving thread's GLib main context
//            (g_main_context_wakeup, called through the PLT after the event is queued);
//   acquire: a posted QEvent::MetaCall or QEvent::DeferredDelete is delivered
//            (QInternal::EventNotifyCallback) in the thread whose context that is, or a
//            QObject is destroyed there (its undelivered events, with the arguments the
//            posting thread copied into them, are deleted by that thread).
// QThreadPool::start(std::function) / waitForDone: the same for a pool task and its end.
// And the way back: Qt reference-counts the slot object of a queued invokeMethod(functor) with
// its own (invisible) atomics, so the posting thread may destroy the lambda, and free what it
// captured, after the receiving thread used it. The posting thread's writes inside the queued
// QMetaObject::invokeMethodImpl (Qt allocating and posting the event, and that destruction) are
// not recorded; a direct or same-thread call, which runs the functor inside, is untouched.
// Nothing else is silenced: an access to shared data that is not ordered by such a hand-off
// (a member written after the emit, read by the other thread) is still reported.
#include <dlfcn.h>

#include <QCoreApplication>
#include <QEvent>
#include <QThread>
#include <QThreadPool>
#include <functional>

extern "C" {
// Weak: the preload is inherited by child processes that are not built with TSan (the
// symbolizer, a launched chainlab); there the shim does nothing.
__attribute__((weak)) void __tsan_acquire(void* addr);
__attribute__((weak)) void __tsan_release(void* addr);
__attribute__((weak)) void AnnotateIgnoreWritesBegin(const char* file, int line);
__attribute__((weak)) void AnnotateIgnoreWritesEnd(const char* file, int line);

// GLib is already loaded by QtCore; declared here so that the shim needs no GLib headers.
struct _GMainContext;
_GMainContext* g_main_context_default();
_GMainContext* g_main_context_get_thread_default();

// Interposes GLib's wake-up, which QEventDispatcherGlib::wakeUp calls on every postEvent.
void g_main_context_wakeup(_GMainContext* context) {
    using Wakeup = void (*)(_GMainContext*);
    static const auto real = reinterpret_cast<Wakeup>(dlsym(RTLD_NEXT, "g_main_context_wakeup"));
    if (__tsan_release != nullptr)
        __tsan_release(context != nullptr ? context : g_main_context_default());
    real(context);
}
}

// QMetaObject::invokeMethodImpl(QObject*, QtPrivate::QSlotObjectBase*, Qt::ConnectionType,
// void*), which the inline QMetaObject::invokeMethod(functor) templates call through the PLT.
bool invokeMethodImpl(QObject* object, void* slot, Qt::ConnectionType type, void* ret) __asm__(
    "_ZN11QMetaObject16invokeMethodImplEP7QObjectPN9QtPrivate15QSlotObjectBaseEN2Qt14ConnectionType"
    "EPv");
bool invokeMethodImpl(QObject* object, void* slot, Qt::ConnectionType type, void* ret) {
    using Invoke = bool (*)(QObject*, void*, Qt::ConnectionType, void*);
    static const auto real =
        reinterpret_cast<Invoke>(dlsym(RTLD_NEXT,
                                       "_ZN11QMetaObject16invokeMethodImplEP7QObjectPN9QtPrivate15Q"
                                       "SlotObjectBaseEN2Qt14ConnectionTypeEPv"));
    const bool queued =
        type == Qt::QueuedConnection || (type == Qt::AutoConnection && object != nullptr &&
                                         object->thread() != QThread::currentThread());
    if (!queued || AnnotateIgnoreWritesBegin == nullptr || AnnotateIgnoreWritesEnd == nullptr)
        return real(object, slot, type, ret);
    AnnotateIgnoreWritesBegin(__FILE__, __LINE__);
    const bool ok = real(object, slot, type, ret);
    AnnotateIgnoreWritesEnd(__FILE__, __LINE__);
    return ok;
}

// QThreadPool hands a task over and reports it done under its QMutex: release at start,
// acquire when the task begins; release when it has returned (and its functor, with what it
// captured, is destroyed), acquire when waitForDone returns true. Both are called by our code
// through the PLT.
void QThreadPool::start(std::function<void()> functionToRun, int priority) {
    using Start = void (*)(QThreadPool*, std::function<void()>, int);
    static const auto real =
        reinterpret_cast<Start>(dlsym(RTLD_NEXT, "_ZN11QThreadPool5startESt8functionIFvvEEi"));
    if (__tsan_release == nullptr || __tsan_acquire == nullptr)
        return real(this, std::move(functionToRun), priority);
    char* const key = reinterpret_cast<char*>(this);
    // Built before the release: the wrapper itself is handed over too.
    std::function<void()> task = [key, f = std::move(functionToRun)]() mutable {
        __tsan_acquire(key);
        f();
        f = nullptr;
        __tsan_release(key + 1);
    };
    __tsan_release(key);
    real(this, std::move(task), priority);
}

bool QThreadPool::waitForDone(int msecs) {
    using Wait = bool (*)(QThreadPool*, int);
    static const auto real =
        reinterpret_cast<Wait>(dlsym(RTLD_NEXT, "_ZN11QThreadPool11waitForDoneEi"));
    const bool done = real(this, msecs);
    if (done && __tsan_acquire != nullptr) __tsan_acquire(reinterpret_cast<char*>(this) + 1);
    return done;
}

// qtHookData (Qt's private qhooks_p.h, exported): slot 4 is called from ~QObject, in the
// destroying thread, before the object's undelivered posted events are deleted there.
extern Q_DECL_IMPORT quintptr qtHookData[];

namespace {

// The context of the calling thread, as QEventDispatcherGlib pushed it (null: the default one).
_GMainContext* currentContext() {
    _GMainContext* context = g_main_context_get_thread_default();
    return context != nullptr ? context : g_main_context_default();
}

bool onEvent(void** data) {
    const auto* event = static_cast<const QEvent*>(data[1]);
    // Posted events only: a queued call, and deleteLater (after QThread::quit, whose wake-up
    // of the thread's context is the release).
    if (event != nullptr &&
        (event->type() == QEvent::MetaCall || event->type() == QEvent::DeferredDelete))
        __tsan_acquire(currentContext());
    return false;  // never consumes the event
}

constexpr int kRemoveQObjectHook = 4;
using RemoveQObjectHook = void (*)(QObject*);
RemoveQObjectHook previousRemoveHook = nullptr;

void onRemoveQObject(QObject* object) {
    __tsan_acquire(currentContext());
    if (previousRemoveHook != nullptr) previousRemoveHook(object);
}

__attribute__((constructor)) void installQueuedCallSync() {
    if (__tsan_acquire == nullptr || __tsan_release == nullptr) return;
    QInternal::registerCallback(QInternal::EventNotifyCallback, onEvent);
    previousRemoveHook = reinterpret_cast<RemoveQObjectHook>(qtHookData[kRemoveQObjectHook]);
    qtHookData[kRemoveQObjectHook] = reinterpret_cast<quintptr>(&onRemoveQObject);
}

}  // namespace

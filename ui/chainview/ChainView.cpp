#include "ChainView.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "ChainGLWidget.hpp"
#include "ChainRenderThread.hpp"
#include "FlowLayout.hpp"
#include "OffscreenGlHost.hpp"
#include "files/PngFile.hpp"

namespace chainlab::ui {

namespace {

constexpr int kScrubberSteps = 10000;
// The chain's picture needs its three caption lines, the blocks and the ground.
constexpr int kMinCanvasHeight = 160;
// An exported picture's layout unit, as the plots' figures': a screen pixel.
constexpr double kScreenDpi = 96.0;

QSize devicePixelsOf(const QWidget* widget) {
    const double dpr = widget->devicePixelRatioF();
    return QSize(static_cast<int>(widget->width() * dpr + 0.5),
                 static_cast<int>(widget->height() * dpr + 0.5));
}

// The offscreen hosts' display: blits the latest picture of the render thread (stretched while
// one of a new size is on its way); it never draws itself.
class ChainImageWidget : public QWidget {
  public:
    // The picture to show for the widget's size in device pixels; null when there is none yet,
    // with *failed set when the renderer cannot draw at all.
    using Picture = std::function<QImage(const QSize& devicePixels, bool* failed)>;
    ChainImageWidget(Picture picture, QWidget* parent)
        : QWidget(parent), picture_(std::move(picture)) {
        setAttribute(Qt::WA_OpaquePaintEvent);
        setMinimumSize(160, 90);
    }

  protected:
    void paintEvent(QPaintEvent*) override {
        bool failed = false;
        QImage image = picture_(devicePixelsOf(this), &failed);
        QPainter painter(this);
        if (image.isNull()) {
            painter.fillRect(rect(), Qt::white);
            if (failed)
                painter.drawText(rect(), Qt::AlignCenter,
                                 QStringLiteral("chain view: no renderer"));
            return;
        }
        if (image.size() == devicePixelsOf(this)) {
            image.setDevicePixelRatio(devicePixelRatioF());
            painter.drawImage(QPointF(0, 0), image);
        } else {
            painter.drawImage(QRectF(rect()), image);
        }
    }

  private:
    Picture picture_;
};

bool hasCoreProfile() {
    QOpenGLContext context;
    context.setFormat(ChainGLWidget::requiredFormat());
    if (!context.create()) return false;
    const QSurfaceFormat format = context.format();
    return format.version() >= qMakePair(3, 3);
}

OffscreenApi offscreenApiOf(ChainView::Host host) {
    return host == ChainView::Host::OSMesa ? OffscreenApi::OSMesa : OffscreenApi::Egl;
}

ChainView::Host hostOf(OffscreenApi api) {
    return api == OffscreenApi::OSMesa ? ChainView::Host::OSMesa : ChainView::Host::Egl;
}

}  // namespace

struct ChainView::Impl {
    ChainView* self = nullptr;
    Host host = Host::Egl;
    QWidget* canvas = nullptr;
    ChainGLWidget* glWidget = nullptr;
    // The offscreen renderer's thread, created on first use; with it the latest picture it
    // delivered (serial: the post it answers; older answers are dropped).
    std::unique_ptr<ChainRenderThread> renderThread;
    QImage picture;
    bool pictureFailed = false;
    quint64 postedSerial = 0, shownSerial = 0;
    QSize postedDevice;

    ChainFrame live, replayed;
    bool haveReplayFrame = false;
    Playback playback = Playback::Live;
    FrameSource source;
    double tauFirst = 0.0, tauLast = 0.0, replayTau = 0.0, replaySpeed = 10.0;
    QTimer replayTimer;
    QElapsedTimer replayClock;

    chainlab::Friction friction;
    chainlab::Excitation excitation;
    bool excitationKnown = false;
    SceneStyle style;

    // Amplitude envelopes of X_0..X_n (a decaying running maximum), for frames without one.
    struct Envelope {
        std::vector<double> values;
        double tau = 0.0;
    };
    Envelope envelope;

    QCheckBox* frictionBox = nullptr;
    QDoubleSpinBox* muSpin = nullptr;
    QDoubleSpinBox* etaSpin = nullptr;
    QComboBox* scaleCombo = nullptr;
    QDoubleSpinBox* factorSpin = nullptr;
    QComboBox* playbackCombo = nullptr;
    QToolButton* playButton = nullptr;
    QDoubleSpinBox* speedSpin = nullptr;
    QSlider* scrubber = nullptr;
    QLabel* tauLabel = nullptr;
    QWidget* replayGroup = nullptr;
    QWidget* header = nullptr;
    QAction* exportSequenceAction = nullptr;

    // A frame completed for drawing: phase from (X, V, Ω) when missing, friction from the
    // scenario in live mode (one state with the toggle), from the trace in replay.
    ChainFrame completed(ChainFrame frame, bool live) const {
        const std::size_t n = frame.X.size();
        if (live) frame.frictionEnabled = friction.enabled;
        if (frame.phase.size() != n && excitationKnown && frame.V.size() == n) {
            frame.phase.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                frame.phase[i] = instantaneousPhase(frame.X[i], frame.V[i], frame.tau,
                                                    excitation.Omega, excitation.phase);
        }
        return frame;
    }

    ChainFrame drawnFrame() const {
        if (playback == Playback::Replay && haveReplayFrame) return completed(replayed, false);
        return completed(live, playback == Playback::Live);
    }

    std::vector<double> amplitudes(const ChainFrame& frame, const Envelope& from) const {
        const std::size_t n = frame.X.size();
        std::vector<double> a(n + 1, 0.0);
        for (std::size_t k = 0; k <= n && k < from.values.size(); ++k) a[k] = from.values[k];
        if (excitationKnown) a[0] = std::abs(excitation.a0);
        if (frame.amplitude.size() == n + 1) return frame.amplitude;
        if (frame.amplitude.size() == n)
            std::copy(frame.amplitude.begin(), frame.amplitude.end(), a.begin() + 1);
        return a;
    }

    void track(const ChainFrame& frame, Envelope& into) const {
        const std::size_t n = frame.X.size();
        auto amplitudeOf = [&](std::size_t k) {
            const double X = k == 0 ? frame.x0 : frame.X[k - 1];
            // With Ω known, sqrt(X² + (X'/Ω)²) is the amplitude of a harmonic at Ω now.
            if (k > 0 && excitationKnown && frame.V.size() == n && excitation.Omega > 0.0)
                return std::hypot(X, frame.V[k - 1] / excitation.Omega);
            return std::abs(X);
        };
        const bool reset = into.values.size() != n + 1 || frame.tau < into.tau;
        const double window =
            excitationKnown && excitation.Omega > 0.0 ? 3.0 * excitation.period() : 20.0;
        const double decay = reset ? 0.0 : std::exp(-(frame.tau - into.tau) / window);
        into.values.resize(n + 1, 0.0);
        for (std::size_t k = 0; k <= n; ++k)
            into.values[k] = std::max(amplitudeOf(k), reset ? 0.0 : into.values[k] * decay);
        into.tau = frame.tau;
    }
    void track(const ChainFrame& frame) { track(frame, envelope); }

    ChainGeometry geometryOf(const ChainFrame& frame, const Envelope& from,
                             const QSizeF& size) const {
        SceneStyle s = style;
        s.mu = friction.mu;
        s.eta = friction.eta;
        return buildChainGeometry(frame, amplitudes(frame, from), s, size);
    }

    ChainGeometry geometry(const QSizeF& size) const {
        return geometryOf(drawnFrame(), envelope, size);
    }

    QImage renderGeometry(const ChainGeometry& g, const QSize& devicePixels, double dpr) {
        if (glWidget) return glWidget->renderImage(g, devicePixels);
        return renderer()->renderNow(g, devicePixels, dpr);
    }

    QImage render(const QSize& devicePixels, double dpr) {
        return renderGeometry(
            geometry(QSizeF(devicePixels.width() / dpr, devicePixels.height() / dpr)), devicePixels,
            dpr);
    }

    ChainRenderThread* renderer() {
        if (!renderThread) {
            renderThread = std::make_unique<ChainRenderThread>(offscreenApiOf(host));
            QObject::connect(renderThread.get(), &ChainRenderThread::frameReady, self,
                             [this](const QImage& image, quint64 serial) { take(image, serial); });
        }
        return renderThread.get();
    }

    // The current frame posted to the render thread at the canvas' size.
    void post() {
        const QSize device = devicePixelsOf(canvas);
        if (device.isEmpty()) return;
        const double dpr = canvas->devicePixelRatioF();
        postedDevice = device;
        renderer()->post(geometry(QSizeF(device.width() / dpr, device.height() / dpr)), device, dpr,
                         ++postedSerial);
    }

    void take(const QImage& image, quint64 serial) {
        if (serial <= shownSerial) return;
        shownSerial = serial;
        picture = image;
        pictureFailed = image.isNull();
        if (canvas) canvas->update();
    }

    QImage pictureFor(const QSize& device, bool* failed) {
        // A new size (a resize, the first showing): drawn for it unless already on its way.
        if (!pictureFailed && picture.size() != device &&
            (postedDevice != device || shownSerial == postedSerial))
            post();
        *failed = pictureFailed;
        return picture;
    }

    // The current frame drawn now and shown (screenshots: the window is grabbed next).
    void renderNow() {
        if (glWidget || !canvas) return;
        const QSize device = devicePixelsOf(canvas);
        if (device.isEmpty()) return;
        take(render(device, canvas->devicePixelRatioF()), ++postedSerial);
        postedDevice = device;
    }

    void refresh() {
        if (!canvas) return;
        if (glWidget)
            canvas->update();
        else
            post();
    }

    void fetchReplayFrame() {
        if (!source) return;
        ChainFrame frame;
        haveReplayFrame = source(replayTau, frame);
        if (haveReplayFrame) {
            replayed = std::move(frame);
            track(replayed);
        }
        if (scrubber) {
            const QSignalBlocker block(scrubber);
            const double span = tauLast - tauFirst;
            scrubber->setValue(span > 0 ? static_cast<int>(std::lround((replayTau - tauFirst) /
                                                                       span * kScrubberSteps))
                                        : 0);
        }
        tauLabel->setText(QStringLiteral("τ = %1").arg(replayTau, 0, 'f', 1));
        refresh();
    }

    void tick() {
        const double seconds = static_cast<double>(replayClock.restart()) / 1000.0;
        replayTau = std::min(replayTau + replaySpeed * seconds, tauLast);
        fetchReplayFrame();
        if (replayTau >= tauLast) setPlaying(false);
    }

    void setPlaying(bool playing) {
        if (playing && (!source || playback != Playback::Replay)) playing = false;
        if (playing && replayTau >= tauLast) replayTau = tauFirst;  // play again from the start
        if (playing) {
            replayClock.start();
            replayTimer.start();
        } else {
            replayTimer.stop();
        }
        const QSignalBlocker block(playButton);
        playButton->setChecked(playing);
        playButton->setText(playing ? QStringLiteral("⏸") : QStringLiteral("▶"));
    }

    void updateControls() {
        const bool replay = playback == Playback::Replay;
        for (QWidget* w : {static_cast<QWidget*>(playButton), static_cast<QWidget*>(speedSpin),
                           static_cast<QWidget*>(scrubber)})
            w->setEnabled(replay && source);
        replayGroup->setVisible(replay);
        updateMinimumHeight();
        exportSequenceAction->setEnabled(static_cast<bool>(source));
        factorSpin->setEnabled(style.scale == DisplacementScale::Fixed);
        const QSignalBlocker block(playbackCombo);
        playbackCombo->setCurrentIndex(replay ? 1 : 0);
        if (!replay) tauLabel->setText(QString());
    }

    void emitFriction() {
        friction.enabled = frictionBox->isChecked();
        friction.mu = muSpin->value();
        friction.eta = etaSpin->value();
        refresh();
        emit self->frictionChanged(friction);
    }

    void updateMinimumHeight() {
        const int needed = header->heightForWidth(self->width()) + kMinCanvasHeight;
        if (needed != self->minimumHeight()) self->setMinimumHeight(needed);
    }

    void buildUi();
};

void ChainView::Impl::buildUi() {
    auto* layout = new QVBoxLayout(self);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    // The header: groups of controls in a row that wraps on a narrow view (a QToolBar would
    // hide the controls that do not fit behind its extension button).
    auto* bar = new QWidget(self);
    bar->setObjectName(QStringLiteral("chainViewToolbar"));
    header = bar;
    auto* flow = new FlowLayout(bar);
    flow->setContentsMargins(4, 2, 4, 2);
    auto group = [bar, flow](const char* name) {
        auto* box = new QWidget(bar);
        box->setObjectName(QLatin1String(name));
        auto* row = new QHBoxLayout(box);
        row->setContentsMargins(0, 0, 0, 0);
        row->setSpacing(4);
        flow->addWidget(box);
        return std::make_pair(box, row);
    };

    auto [frictionGroup, frictionRow] = group("frictionControls");
    frictionBox = new QCheckBox(tr("Dry friction"), frictionGroup);
    frictionBox->setObjectName(QStringLiteral("frictionToggle"));
    frictionBox->setToolTip(
        tr("Coulomb friction on every mass, f = −(2μ/π)·arctan(η·dXᵢ/dτ) "
           "(Eq. 43); applied to the running scenario at once"));
    muSpin = new QDoubleSpinBox(frictionGroup);
    muSpin->setObjectName(QStringLiteral("frictionMu"));
    muSpin->setDecimals(4);
    muSpin->setRange(0.0, 10.0);
    muSpin->setSingleStep(0.01);
    muSpin->setPrefix(QStringLiteral("μ = "));
    muSpin->setToolTip(tr("μ: friction coefficient (Eq. 43)"));
    etaSpin = new QDoubleSpinBox(frictionGroup);
    etaSpin->setObjectName(QStringLiteral("frictionEta"));
    etaSpin->setDecimals(0);
    etaSpin->setRange(1.0, 1e9);
    etaSpin->setSingleStep(1e4);
    etaSpin->setPrefix(QStringLiteral("η = "));
    etaSpin->setToolTip(tr("η: sharpness of the smoothed sign function (Eq. 43; the paper: 1e5)"));
    const QSignalBlocker b1(muSpin), b2(etaSpin);
    muSpin->setValue(friction.mu);
    etaSpin->setValue(friction.eta);
    frictionRow->addWidget(frictionBox);
    frictionRow->addWidget(muSpin);
    frictionRow->addWidget(etaSpin);
    connect(frictionBox, &QCheckBox::toggled, self, [this] { emitFriction(); });
    connect(muSpin, &QDoubleSpinBox::editingFinished, self, [this] {
        if (muSpin->value() != friction.mu) emitFriction();
    });
    connect(etaSpin, &QDoubleSpinBox::editingFinished, self, [this] {
        if (etaSpin->value() != friction.eta) emitFriction();
    });

    auto [scaleGroup, scaleRow] = group("scaleControls");
    scaleCombo = new QComboBox(scaleGroup);
    scaleCombo->setObjectName(QStringLiteral("scaleMode"));
    // Short names in the header; the caption over the chain spells the mode out.
    scaleCombo->addItem(tr("auto"));
    scaleCombo->setItemData(0, tr("Per-mass normalised: each Xᵢ ÷ its own amplitude"),
                            Qt::ToolTipRole);
    scaleCombo->addItem(tr("fixed"));
    scaleCombo->setItemData(1, tr("The true scale magnified by the factor, clipped"),
                            Qt::ToolTipRole);
    scaleCombo->addItem(tr("true"));
    scaleCombo->setItemData(2, tr("One factor for X₀ and every mass: relative sizes are real"),
                            Qt::ToolTipRole);
    scaleCombo->setToolTip(
        tr("Displacement scale: per-mass normalised, the true scale "
           "magnified by a factor, or one factor for all"));
    factorSpin = new QDoubleSpinBox(scaleGroup);
    factorSpin->setObjectName(QStringLiteral("scaleFactor"));
    factorSpin->setRange(1.0, 1e6);
    factorSpin->setDecimals(0);
    factorSpin->setValue(style.fixedFactor);
    factorSpin->setPrefix(QStringLiteral("×"));
    factorSpin->setToolTip(tr("Magnification of the fixed scale"));
    auto* scaleLabel = new QLabel(tr("scale"), scaleGroup);
    scaleLabel->setObjectName(QStringLiteral("scaleLabel"));
    scaleRow->addWidget(scaleLabel);
    scaleRow->addWidget(scaleCombo);
    scaleRow->addWidget(factorSpin);
    connect(scaleCombo, qOverload<int>(&QComboBox::currentIndexChanged), self, [this](int index) {
        const DisplacementScale modes[] = {DisplacementScale::Auto, DisplacementScale::Fixed,
                                           DisplacementScale::True};
        self->setDisplacementScale(modes[std::clamp(index, 0, 2)], factorSpin->value());
    });
    connect(factorSpin, qOverload<double>(&QDoubleSpinBox::valueChanged), self,
            [this](double f) { self->setDisplacementScale(style.scale, f); });

    auto [modeGroup, modeRow] = group("playbackControls");
    playbackCombo = new QComboBox(modeGroup);
    playbackCombo->setObjectName(QStringLiteral("playbackMode"));
    playbackCombo->addItem(tr("live"));
    playbackCombo->addItem(tr("replay"));
    playbackCombo->setToolTip(tr("Follow the running simulation, or replay the stored trace"));
    modeRow->addWidget(playbackCombo);
    // The replay's controls, shown in replay only (live, they have nothing to act on).
    auto [replay, replayRow] = group("replayControls");
    replayGroup = replay;
    playButton = new QToolButton(replay);
    playButton->setObjectName(QStringLiteral("replayPlay"));
    playButton->setCheckable(true);
    playButton->setText(QStringLiteral("▶"));
    playButton->setToolTip(tr("Play or pause the replay"));
    speedSpin = new QDoubleSpinBox(replay);
    speedSpin->setObjectName(QStringLiteral("replaySpeed"));
    speedSpin->setRange(0.01, 1e5);
    speedSpin->setValue(replaySpeed);
    speedSpin->setSuffix(QStringLiteral(" τ/s"));
    speedSpin->setToolTip(tr("Replay speed: τ per second"));
    scrubber = new QSlider(Qt::Horizontal, replay);
    scrubber->setObjectName(QStringLiteral("replayScrubber"));
    scrubber->setRange(0, kScrubberSteps);
    scrubber->setMinimumWidth(140);
    scrubber->setToolTip(tr("τ of the replayed frame within the stored trace"));
    tauLabel = new QLabel(replay);
    tauLabel->setObjectName(QStringLiteral("replayTau"));
    tauLabel->setMinimumWidth(
        tauLabel->fontMetrics().horizontalAdvance(QStringLiteral("τ = 000000.0")));
    replayRow->addWidget(playButton);
    replayRow->addWidget(speedSpin);
    replayRow->addWidget(scrubber);
    replayRow->addWidget(tauLabel);
    connect(
        playbackCombo, qOverload<int>(&QComboBox::currentIndexChanged), self,
        [this](int index) { self->setPlayback(index == 1 ? Playback::Replay : Playback::Live); });
    connect(playButton, &QToolButton::toggled, self, [this](bool on) { setPlaying(on); });
    connect(speedSpin, qOverload<double>(&QDoubleSpinBox::valueChanged), self,
            [this](double v) { replaySpeed = v; });
    connect(scrubber, &QSlider::valueChanged, self, [this](int v) {
        replayTau = tauFirst + (tauLast - tauFirst) * v / kScrubberSteps;
        fetchReplayFrame();
    });

    // The exports, used now and then: one button with a menu.
    auto [exportGroup, exportRow] = group("exportControls");
    auto* exportButton = new QToolButton(exportGroup);
    exportButton->setObjectName(QStringLiteral("chainExport"));
    exportButton->setText(tr("Export"));
    exportButton->setPopupMode(QToolButton::InstantPopup);
    exportButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto* exportMenu = new QMenu(exportButton);
    exportButton->setMenu(exportMenu);
    exportRow->addWidget(exportButton);
    auto* png = exportMenu->addAction(tr("PNG image…"));
    png->setObjectName(QStringLiteral("exportPng"));
    png->setToolTip(tr("Export the view as a PNG image"));
    connect(png, &QAction::triggered, self, &ChainView::pngExportRequested);
    auto* sequence = exportMenu->addAction(tr("Frame sequence…"));
    sequence->setObjectName(QStringLiteral("exportSequence"));
    sequence->setToolTip(tr("Export the stored trace's replay as numbered PNG frames"));
    connect(sequence, &QAction::triggered, self, &ChainView::frameSequenceExportRequested);
    exportSequenceAction = sequence;
    layout->addWidget(bar);

    replayTimer.setInterval(33);  // ~30 Hz, like the other views
    connect(&replayTimer, &QTimer::timeout, self, [this] { tick(); });

    if (host == Host::Widget) {
        glWidget = new ChainGLWidget([this](const QSizeF& size) { return geometry(size); }, self);
        canvas = glWidget;
    } else {
        canvas = new ChainImageWidget(
            [this](const QSize& device, bool* failed) { return pictureFor(device, failed); }, self);
    }
    canvas->setObjectName(QStringLiteral("chainCanvas"));
    canvas->setMinimumHeight(kMinCanvasHeight);
    canvas->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    layout->addWidget(canvas, 1);
    updateControls();
}

ChainView::ChainView(QWidget* parent) : ChainView(Host::Auto, parent) {}

ChainView::ChainView(Host host, QWidget* parent) : QWidget(parent), impl_(new Impl) {
    impl_->self = this;
    impl_->host = host == Host::Auto ? availableHost() : host;
    setObjectName(QStringLiteral("chainView"));
    impl_->buildUi();
}

ChainView::~ChainView() {
    impl_->replayTimer.stop();
    delete impl_;
}

void ChainView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    impl_->updateMinimumHeight();
}

bool ChainView::event(QEvent* event) {
    // A group shown or hidden, or a new font, changes the header's rows without a resize.
    if (event->type() == QEvent::LayoutRequest) impl_->updateMinimumHeight();
    return QWidget::event(event);
}

ChainView::Host ChainView::availableHost() {
    static const Host resolved = [] {
        const QByteArray forced = qgetenv("CHAINLAB_GL_HOST").toLower();
        if (forced == "egl") return Host::Egl;
        if (forced == "osmesa") {
            if (!makeOffscreenHost(OffscreenApi::OSMesa))
                qWarning("CHAINLAB_GL_HOST=osmesa: this build has no OSMesa host");
            return Host::OSMesa;
        }
        if (forced == "widget") return Host::Widget;
        if (!forced.isEmpty())
            qWarning("CHAINLAB_GL_HOST=%s ignored (egl, osmesa or widget)", forced.constData());
        const QString platform = QGuiApplication::platformName();
        // QOpenGLWidget crashes on the offscreen platform; minimal has no GL either.
        if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal") ||
            !hasCoreProfile())
            return hostOf(preferredOffscreenApi());
        return Host::Widget;
    }();
    return resolved;
}

ChainView::Host ChainView::host() const {
    return impl_->host;
}

QString ChainView::rendererInfo() const {
    if (impl_->glWidget)
        return QStringLiteral("QOpenGLWidget host, GL %1").arg(impl_->glWidget->glInfo());
    const QString name = offscreenApiName(offscreenApiOf(impl_->host));
    QString info;
    impl_->renderer()->call([&](OffscreenGlHost* h) {
        if (h == nullptr)
            info = QStringLiteral("%1 host: not in this build").arg(name);
        else if (!h->ensure())
            info = QStringLiteral("%1 host: %2").arg(name, h->error());
        else
            info = QStringLiteral("%1 host (%2), GL %3, %4")
                       .arg(name, h->contextInfo(), h->glVersion(), h->glRenderer());
    });
    return info;
}

void ChainView::showFrame(const ChainFrame& frame) {
    impl_->live = frame;
    if (impl_->playback == Playback::Live) {
        impl_->track(frame);
        impl_->refresh();
    }
}

void ChainView::setReplaySource(FrameSource frameAt, double tauFirst, double tauLast) {
    impl_->source = std::move(frameAt);
    impl_->tauFirst = tauFirst;
    impl_->tauLast = std::max(tauFirst, tauLast);
    impl_->replayTau = std::clamp(impl_->replayTau, impl_->tauFirst, impl_->tauLast);
    if (!impl_->source) setPlayback(Playback::Live);
    impl_->updateControls();
    if (impl_->playback == Playback::Replay) impl_->fetchReplayFrame();
}

void ChainView::setFriction(const chainlab::Friction& friction) {
    impl_->friction = friction;
    const QSignalBlocker b1(impl_->frictionBox), b2(impl_->muSpin), b3(impl_->etaSpin);
    impl_->frictionBox->setChecked(friction.enabled);
    impl_->muSpin->setValue(friction.mu);
    impl_->etaSpin->setValue(friction.eta);
    impl_->refresh();
}

chainlab::Friction ChainView::friction() const {
    return impl_->friction;
}

void ChainView::setExcitation(const chainlab::Excitation& excitation) {
    impl_->excitation = excitation;
    impl_->excitationKnown = excitation.Omega > 0.0 && std::isfinite(excitation.Omega);
    impl_->refresh();
}

void ChainView::setDisplacementScale(DisplacementScale scale, double fixedFactor) {
    impl_->style.scale = scale;
    if (fixedFactor > 0.0) impl_->style.fixedFactor = fixedFactor;
    const QSignalBlocker b1(impl_->scaleCombo), b2(impl_->factorSpin);
    impl_->scaleCombo->setCurrentIndex(scale == DisplacementScale::Auto    ? 0
                                       : scale == DisplacementScale::Fixed ? 1
                                                                           : 2);
    impl_->factorSpin->setValue(impl_->style.fixedFactor);
    impl_->updateControls();
    impl_->refresh();
}

void ChainView::setTextScale(double scale) {
    if (!(scale > 0.0) || scale == impl_->style.textScale) return;
    impl_->style.textScale = scale;
    impl_->refresh();
}

double ChainView::textScale() const {
    return impl_->style.textScale;
}

DisplacementScale ChainView::displacementScale() const {
    return impl_->style.scale;
}
double ChainView::fixedFactor() const {
    return impl_->style.fixedFactor;
}

void ChainView::setPlayback(Playback playback) {
    if (playback == Playback::Replay && !impl_->source) playback = Playback::Live;
    impl_->playback = playback;
    if (playback == Playback::Live) {
        impl_->setPlaying(false);
        impl_->track(impl_->live);
    } else {
        impl_->fetchReplayFrame();
    }
    impl_->updateControls();
    impl_->refresh();
}

ChainView::Playback ChainView::playback() const {
    return impl_->playback;
}

void ChainView::setReplayTau(double tau) {
    impl_->replayTau = std::clamp(tau, impl_->tauFirst, impl_->tauLast);
    if (impl_->playback == Playback::Replay) impl_->fetchReplayFrame();
}

double ChainView::replayTau() const {
    return impl_->replayTau;
}

void ChainView::setReplaySpeed(double tauPerSecond) {
    if (tauPerSecond > 0.0) impl_->speedSpin->setValue(tauPerSecond);
}

void ChainView::setReplayPlaying(bool playing) {
    impl_->setPlaying(playing);
}

ChainFrame ChainView::currentFrame() const {
    return impl_->drawnFrame();
}

void ChainView::finishRendering() {
    impl_->renderNow();
}

QWidget* ChainView::canvas() const {
    return impl_->canvas;
}

QImage ChainView::renderImage(const QSize& size, double dpi) {
    if (size.isEmpty() || !(dpi > 0.0) || !std::isfinite(dpi)) return {};
    QImage image = impl_->render(size, dpi / kScreenDpi);
    const int dotsPerMeter = static_cast<int>(std::lround(dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    return image;
}

bool ChainView::exportPng(const QString& path, const QSize& size, QString* error) {
    const QImage image = renderImage(size);
    if (image.isNull()) {
        if (error) *error = tr("the chain view could not be rendered");
        return false;
    }
    QString problem;
    if (!writePngAtomically(image, path, &problem)) {
        if (error) *error = tr("cannot write %1: %2").arg(path, problem);
        return false;
    }
    return true;
}

bool ChainView::hasReplaySource() const {
    return static_cast<bool>(impl_->source);
}

double ChainView::replayFirstTau() const {
    return impl_->tauFirst;
}

double ChainView::replayLastTau() const {
    return impl_->tauLast;
}

double ChainView::replaySpeed() const {
    return impl_->replaySpeed;
}

bool ChainView::renderReplay(const std::vector<double>& taus, const QSize& size, double dpi,
                             const ReplayPicture& take, QString* error) {
    const auto fail = [error](const QString& message) {
        if (error) *error = message;
        return false;
    };
    if (!impl_->source) return fail(tr("Trace: no stored trace to replay"));
    if (size.isEmpty() || !(dpi > 0.0) || !std::isfinite(dpi))
        return fail(tr("Size: %1 × %2 px at %3 dpi cannot be drawn")
                        .arg(size.width())
                        .arg(size.height())
                        .arg(dpi));
    // Drawn from copies: what the view shows (and its envelopes) stays as it is, even when the
    // caller lets events run between pictures.
    const FrameSource source = impl_->source;
    const double dpr = dpi / kScreenDpi;
    const QSizeF layout(size.width() / dpr, size.height() / dpr);
    const int dotsPerMeter = static_cast<int>(std::lround(dpi / 0.0254));
    Impl::Envelope envelope;
    for (std::size_t k = 0; k < taus.size(); ++k) {
        ChainFrame frame;
        if (!source(taus[k], frame))
            return fail(tr("Trace: no stored state near τ = %1").arg(taus[k], 0, 'g', 8));
        frame = impl_->completed(std::move(frame), false);
        impl_->track(frame, envelope);
        QImage image = impl_->renderGeometry(impl_->geometryOf(frame, envelope, layout), size, dpr);
        if (image.isNull())
            return fail(tr("the chain view could not be drawn at %1 × %2 px")
                            .arg(size.width())
                            .arg(size.height()));
        image.setDotsPerMeterX(dotsPerMeter);
        image.setDotsPerMeterY(dotsPerMeter);
        if (!take(k, image)) break;
    }
    return true;
}

}  // namespace chainlab::ui

#include "ChainGLWidget.hpp"

#include <QOffscreenSurface>
#include <QOpenGLContext>

namespace chainlab::ui {

namespace {

GlLoader loaderFor(QOpenGLContext* context) {
    return [context](const char* name) -> GlProc {
        return reinterpret_cast<GlProc>(context->getProcAddress(name));
    };
}

}  // namespace

ChainGLWidget::ChainGLWidget(GeometrySource source, QWidget* parent)
    : QOpenGLWidget(parent), source_(std::move(source)) {
    setFormat(requiredFormat());
    setMinimumSize(160, 90);
}

ChainGLWidget::~ChainGLWidget() {
    releaseGl();
    // ~QOpenGLWidget destroys the context after this object's members: its aboutToBeDestroyed
    // must not call releaseGl on the half-destroyed widget (UBSan: vptr downcast).
    if (QOpenGLContext* c = context())
        disconnect(c, &QOpenGLContext::aboutToBeDestroyed, this, &ChainGLWidget::releaseGl);
    if (spareRenderer_ && spareContext_ && spareContext_->makeCurrent(spareSurface_.get())) {
        spareRenderer_->release();
        spareContext_->doneCurrent();
    }
}

QSurfaceFormat ChainGLWidget::requiredFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(0);
    format.setStencilBufferSize(0);
    format.setSamples(0);
    return format;
}

void ChainGLWidget::releaseGl() {
    if (!renderer_.isInitialized()) return;
    makeCurrent();
    renderer_.release();
    doneCurrent();
}

void ChainGLWidget::initializeGL() {
    // The context can be recreated (e.g. when the widget is re-parented): drop GL objects first.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ChainGLWidget::releaseGl,
            Qt::UniqueConnection);
    QString why;
    if (!renderer_.initialize(loaderFor(context()), &why))
        error_ = QStringLiteral("QOpenGLWidget renderer: %1").arg(why);
}

void ChainGLWidget::paintGL() {
    if (!renderer_.isInitialized() || !source_) return;
    const double dpr = devicePixelRatioF();
    const QSize device(static_cast<int>(width() * dpr + 0.5),
                       static_cast<int>(height() * dpr + 0.5));
    renderer_.render(source_(QSizeF(width(), height())), defaultFramebufferObject(), device, dpr);
}

QString ChainGLWidget::glInfo() {
    if (context() == nullptr || !renderer_.isInitialized())
        return QStringLiteral("not initialised");
    makeCurrent();
    const QString info = renderer_.glVersion() + QStringLiteral(", ") + renderer_.glRenderer();
    doneCurrent();
    return info;
}

QImage ChainGLWidget::renderImage(const ChainGeometry& geometry, const QSize& devicePixels) {
    const double dpr =
        geometry.size.width() > 0 ? devicePixels.width() / geometry.size.width() : 1.0;
    if (context() != nullptr && renderer_.isInitialized()) {
        makeCurrent();
        QImage image = renderer_.renderToImage(geometry, devicePixels, dpr);
        doneCurrent();
        return image;
    }
    if (!spareContext_) {
        spareContext_ = std::make_unique<QOpenGLContext>();
        spareContext_->setFormat(requiredFormat());
        spareSurface_ = std::make_unique<QOffscreenSurface>();
        spareSurface_->setFormat(requiredFormat());
        spareSurface_->create();
        spareRenderer_ = std::make_unique<ChainRenderer>();
        if (!spareContext_->create() || !spareContext_->makeCurrent(spareSurface_.get())) {
            error_ = QStringLiteral("no OpenGL 3.3 core context for export");
            return {};
        }
        QString why;
        if (!spareRenderer_->initialize(loaderFor(spareContext_.get()), &why)) error_ = why;
        spareContext_->doneCurrent();
    }
    if (!spareRenderer_->isInitialized() || !spareContext_->makeCurrent(spareSurface_.get()))
        return {};
    QImage image = spareRenderer_->renderToImage(geometry, devicePixels, dpr);
    spareContext_->doneCurrent();
    return image;
}

}  // namespace chainlab::ui

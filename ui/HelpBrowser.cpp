#include "HelpBrowser.hpp"

#include <QAbstractTextDocumentLayout>
#include <QAction>
#include <QCoreApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QPointer>
#include <QScrollBar>
#include <QStatusBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTimer>
#include <QToolBar>
#include <QUrl>
#include <QVBoxLayout>

namespace chainlab::ui {

namespace {

// The compiled-in resource, else the installed copy (share/doc/chainlab next to bin/).
QUrl documentUrl(const QString& document) {
    const QString resource = QStringLiteral(":/docs/") + document;
    if (QFileInfo::exists(resource)) return QUrl(QStringLiteral("qrc") + resource);
    const QFileInfo installed(QDir(QCoreApplication::applicationDirPath())
                                  .filePath(QStringLiteral("../share/doc/chainlab/") + document));
    if (installed.exists()) return QUrl::fromLocalFile(installed.canonicalFilePath());
    return {};
}

QUrl withoutFragment(QUrl url) {
    url.setFragment(QString());
    return url;
}

struct ViewSection {
    const char* objectName;  // as MainWindow and SweepDock name their docks and bars
    const char* section;     // a section number, or a heading's anchor (a subsection)
};
constexpr ViewSection kViewSections[] = {
    {"ParametersDock", "5.2"},
    {"ChainViewDock", "5.3"},
    {"TimeSeriesDock", "5.4"},
    {"PhaseDock", "5.5"},
    {"CorrelationDock", "5.6"},
    {"SlowFlowDock", "5.7"},
    {"ModesDock", "5.8"},
    {"OscillatorsDock", "5.9"},
    {"NotesDock", "5.9"},
    {"SweepDock", "5.10"},
    {"RunToolBar", "5.11"},
    {"BifurcationDock", "bifurcation-diagram"},
    {"BasinDock", "basins-of-attraction"},
    {"MultistabilityDock", "multistability-map"},
    {"ContinuationDock", "5.19"},
    {"LyapunovDock", "5.18"},
    {"SectionDock", "section-tab"},
    {"SpectrumDock", "spectrum-tab"},
    {"SpaceTimeDock", "spacetime-tab"},
};

}  // namespace

HelpBrowser::HelpBrowser(QWidget* parent) : QWidget(parent, Qt::Window) {
    setObjectName(QStringLiteral("HelpBrowser"));
    setWindowTitle(tr("ChainLab help"));
    browser_ = new QTextBrowser;
    browser_->setObjectName(QStringLiteral("HelpText"));
    // Links are followed here: QTextBrowser's own #fragment lookup needs HTML anchors, which
    // Markdown headings do not have.
    browser_->setOpenLinks(false);
    connect(browser_, &QTextBrowser::anchorClicked, this, &HelpBrowser::followLink);

    auto* bar = new QToolBar;
    QAction* back = bar->addAction(tr("◀ Back"), browser_, &QTextBrowser::backward);
    back->setShortcut(QKeySequence::Back);
    back->setEnabled(false);
    QAction* forward = bar->addAction(tr("Forward ▶"), browser_, &QTextBrowser::forward);
    forward->setShortcut(QKeySequence::Forward);
    forward->setEnabled(false);
    connect(browser_, &QTextBrowser::backwardAvailable, back, &QAction::setEnabled);
    connect(browser_, &QTextBrowser::forwardAvailable, forward, &QAction::setEnabled);
    bar->addSeparator();
    bar->addAction(tr("Manual"), this, [this] { showDocument(QStringLiteral("manual.md")); })
        ->setToolTip(tr("The ChainLab manual, from its contents"));
    bar->addAction(tr("Teaching guide"), this,
                   [this] { showDocument(QStringLiteral("teaching.md")); })
        ->setToolTip(tr("Lesson plans: in-phase and anti-phase, resonance, dry friction"));
    auto* close = new QAction(this);
    close->setShortcut(QKeySequence(Qt::Key_Escape));
    connect(close, &QAction::triggered, this, &QWidget::close);
    addAction(close);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(bar);
    layout->addWidget(browser_, 1);
    resize(900, 780);
}

HelpBrowser* HelpBrowser::open(QWidget* owner, const QString& section, const QString& document) {
    HelpBrowser* help =
        owner ? owner->findChild<HelpBrowser*>(QString(), Qt::FindDirectChildrenOnly) : nullptr;
    if (!help) {
        help = new HelpBrowser(owner);
        if (!owner) help->setAttribute(Qt::WA_DeleteOnClose);
    }
    // Shown first, so that the section is scrolled to in the final page width.
    help->show();
    help->raise();
    help->activateWindow();
    help->showDocument(document, section);
    return help;
}

QString HelpBrowser::sectionFor(const QWidget* widget) {
    for (const QWidget* w = widget; w; w = w->parentWidget()) {
        const QString name = w->objectName();
        for (const ViewSection& v : kViewSections) {
            if (name == QLatin1String(v.objectName)) return QString::fromLatin1(v.section);
        }
        if (qobject_cast<const QStatusBar*>(w)) return QStringLiteral("5.11");
    }
    return QString();
}

QString HelpBrowser::headingAnchor(const QString& heading) {
    // GitHub keeps letters, marks, decimal digits, '_' and '-', turns spaces into '-'.
    QString anchor;
    for (const QChar c : heading.trimmed().toLower()) {
        if (c.isLetter() || c.isMark() || c.isDigit() || c == u'_' || c == u'-')
            anchor += c;
        else if (c == u' ')
            anchor += u'-';
    }
    return anchor;
}

bool HelpBrowser::showDocument(const QString& document, const QString& section) {
    const QUrl url = documentUrl(document);
    if (url.isEmpty()) {
        browser_->setMarkdown(tr("# ChainLab help\n\n%1 was not found, neither in the program's "
                                 "resources nor in share/doc/chainlab.")
                                  .arg(document));
        setWindowTitle(tr("ChainLab help"));
        return false;
    }
    if (withoutFragment(browser_->source()) != url)
        browser_->setSource(url, QTextDocument::MarkdownResource);
    setWindowTitle(documentTitle());
    if (!section.isEmpty()) return showSection(section);
    browser_->moveCursor(QTextCursor::Start);
    browser_->verticalScrollBar()->setValue(0);
    return true;
}

bool HelpBrowser::showSection(const QString& section) {
    const QString wanted = section.startsWith(u'#') ? section.mid(1) : section;
    if (wanted.isEmpty()) return false;
    QTextDocument* document = browser_->document();
    for (QTextBlock block = document->begin(); block.isValid(); block = block.next()) {
        if (block.blockFormat().headingLevel() == 0) continue;
        const QString text = block.text().trimmed();
        if (!text.startsWith(wanted + u' ') && headingAnchor(text) != wanted) continue;
        browser_->setTextCursor(QTextCursor(block));
        // The heading at the top of the page, now and once the page has its final layout.
        const int number = block.blockNumber();
        auto scroll = [browser = QPointer<QTextBrowser>(browser_), number] {
            if (!browser) return;
            const QTextBlock b = browser->document()->findBlockByNumber(number);
            const QRectF r = browser->document()->documentLayout()->blockBoundingRect(b);
            browser->verticalScrollBar()->setValue(static_cast<int>(r.top()));
        };
        scroll();
        QTimer::singleShot(0, browser_, scroll);
        return true;
    }
    return false;
}

QString HelpBrowser::documentTitle() const {
    for (QTextBlock block = browser_->document()->begin(); block.isValid(); block = block.next()) {
        if (block.blockFormat().headingLevel() == 1) return block.text().trimmed();
    }
    return QString();
}

QString HelpBrowser::currentHeading() const {
    const QTextBlock block = browser_->textCursor().block();
    return block.blockFormat().headingLevel() > 0 ? block.text().trimmed() : QString();
}

void HelpBrowser::followLink(const QUrl& url) {
    const QString scheme = url.scheme();
    if (scheme == QLatin1String("http") || scheme == QLatin1String("https") ||
        scheme == QLatin1String("mailto")) {
        QDesktopServices::openUrl(url);
        return;
    }
    const QUrl target = browser_->source().resolved(url);
    const QUrl document = withoutFragment(target);
    const bool otherDocument = document != withoutFragment(browser_->source());
    if (otherDocument) {
        browser_->setSource(document, QTextDocument::MarkdownResource);
        setWindowTitle(documentTitle());
    }
    if (target.hasFragment())
        showSection(target.fragment());
    else if (otherDocument)
        browser_->verticalScrollBar()->setValue(0);
}

}  // namespace chainlab::ui

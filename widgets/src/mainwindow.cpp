#include "perigee/widgets/mainwindow.h"

#include "perigee/base/limits.h"
#include "perigee/io/design_report.h"
#include "perigee/io/families_report.h"
#include "perigee/io/report.h"
#include "perigee/io/session.h"
#include "perigee/model/reasontext.h"
#include "perigee/widgets/coppspanel.h"
#include "perigee/widgets/departurepanel.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/familieschart.h"
#include "perigee/widgets/figureexportdialog.h"
#include "perigee/widgets/orbitview.h"
#include "perigee/widgets/parameterpanel.h"
#include "perigee/widgets/plotbase.h"
#include "perigee/widgets/plotstyle.h"
#include "perigee/widgets/resultspresenter.h"
#include "perigee/widgets/schedulechart.h"
#include "perigee/widgets/scheduletable.h"
#include "perigee/widgets/settingscommand.h"
#include "perigee/widgets/tradeoffchart.h"
#include "perigee/widgets/verificationchart.h"

#include <qcustomplot.h>

#include <QAbstractSpinBox>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QWhatsThis>

#include <cmath>

namespace perigee::widgets {

namespace {
constexpr int maxRecentFiles = 8;

QString quantitiesHelp()
{
    return QObject::tr(
        "<p><b>\u03BB</b> (a length): the multiplier of the transfer-time constraint in Singleton's "
        "optimisation. \u03BB = 0 is the time-open schedule, the least gravity loss with the transfer time "
        "free; \u03BB &gt; 0 shortens the coasts (less time, more loss) and \u03BB &lt; 0 lengthens them. Below a fold the family has no "
        "schedule.</p>"
        "<p><b>T_s</b>: the total coast time between the first and the last burn. In the required-T_s mode "
        "you give T_s and \u03BB is solved.</p>"
        "<p><b>Tb_max = \u221A(R\u00B3/\u03BC)</b>: the short-burn limit (3.1-11). Robbins' loss "
        "formula holds for burns shorter than this; schedules with a longer burn are shown faded and "
        "called infeasible.</p>"
        "<p><b>C3 = V\u221E\u00B2</b>: the target orbit's energy; negative for a bound ellipse whose perigee "
        "is the parking orbit (give it by its apogee altitude).</p>");
}
const char* const settingsGeometry = "window/geometry";
const char* const settingsState = "window/state";
const char* const settingsLastSession = "session/last";
const char* const settingsLastFile = "session/lastFile";
const char* const settingsRecent = "session/recent";

QString writeBytes(const QString& path, const QByteArray& bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return QObject::tr("Cannot write %1: %2").arg(path, file.errorString());
    if (file.write(bytes) != bytes.size() || !file.commit())
        return QObject::tr("Cannot write %1: %2").arg(path, file.errorString());
    return {};
}

QSplitter* splitter(Qt::Orientation orientation, const char* name, QWidget* first, QWidget* second, int firstStretch,
                    int secondStretch)
{
    auto* split = new QSplitter(orientation);
    split->setObjectName(QLatin1String(name));
    split->addWidget(first);
    split->addWidget(second);
    split->setStretchFactor(0, firstStretch);
    split->setStretchFactor(1, secondStretch);
    return split;
}
} // namespace

MainWindow::MainWindow(QWidget* parent) : MainWindow(Options{}, parent) {}

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent), m_options(options), m_model(new model::WorkbenchModel(this)), m_undo(new QUndoStack(this))
{
    setObjectName(QStringLiteral("perigeeMainWindow"));
    if (QFile::exists(QStringLiteral(":/perigee/perigee.svg")))
        setWindowIcon(QIcon(QStringLiteral(":/perigee/perigee.svg")));
    buildUi();
    buildActions();
    connect(m_model, &model::WorkbenchModel::settingsChanged, this, &MainWindow::onSettingsChanged);
    connect(m_model, &model::WorkbenchModel::resultsChanged, this, &MainWindow::onResultsChanged);
    connect(m_model, &model::WorkbenchModel::backgroundResultsChanged, this, &MainWindow::onBackgroundResults);
    connect(m_model, &model::WorkbenchModel::busyChanged, this, &MainWindow::onBusy);
    connect(m_model, &model::WorkbenchModel::backgroundProgress, this, [this](int done, int total, const QString& what) {
        m_progress->setRange(0, total);
        m_progress->setValue(done);
        m_progress->setFormat(what.isEmpty() ? QStringLiteral("%v/%m") : what + QStringLiteral(" (%v/%m)"));
    });
    connect(m_undo, &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(m_panel, &ParameterPanel::edited, this, [this](const io::WorkbenchSettings& next, int field) {
        applySettings(next, field, tr("Change parameter"));
    });
    // Every text field of the window (the parameter dock's and the tabs'): their ShortcutOverride
    // goes through eventFilter, so that the window's shortcuts win over a field's own keys.
    for (QLineEdit* line : findChildren<QLineEdit*>())
        line->installEventFilter(this);
    for (QAbstractSpinBox* spin : findChildren<QAbstractSpinBox*>())
        spin->installEventFilter(this);
    if (m_options.useSettings)
        restoreFromSettings();
    setCleanState();
    m_shownUnits = m_model->settings().units;
    for (PlotBase* plot : plotWidgets())
        plot->setUnits(m_shownUnits);
    onSettingsChanged();
    onResultsChanged();
    updateTitle();
}

MainWindow::~MainWindow()
{
    // QUndoStack emits cleanChanged from its own destructor, which runs after ours (in
    // QObject's deleteChildren): by then this is no longer a MainWindow (UBSan: vptr).
    m_undo->disconnect(this);
}

void MainWindow::buildUi()
{
    m_panel = new ParameterPanel(m_model);
    auto* scroll = new QScrollArea;
    scroll->setWidget(m_panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumWidth(m_panel->sizeHint().width() + 24);
    auto* dock = new QDockWidget(tr("Parameters"), this);
    dock->setObjectName(QStringLiteral("parametersDock"));
    dock->setWidget(scroll);
    // Closable, so that View > Parameters can hide and show it.
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
    addDockWidget(Qt::LeftDockWidgetArea, dock);

    m_scheduleChart = new ScheduleChart;
    m_orbitView = new OrbitView;
    QSplitter* top = splitter(Qt::Horizontal, "topSplitter", m_scheduleChart, m_orbitView, 3, 2);

    m_tabs = new QTabWidget;
    m_tabs->setObjectName(QStringLiteral("plotTabs"));
    m_tradeoffChart = new TradeoffChart;
    m_tabs->addTab(m_tradeoffChart, tr("&Tradeoff"));
    connect(m_tradeoffChart, &TradeoffChart::pointSelected, this, [this](int burns, double lambda, double) {
        const TradeoffPick pick = pickTradeoffPoint(m_model->settings(), burns, lambda);
        applySettings(pick.settings, -1, tr("Select tradeoff point"));
        if (!pick.message.isEmpty())
            statusBar()->showMessage(pick.message, 6000);
    });
    // The Loss against N tab: the finite-burn design for every N, fed with every valid result's problem.
    m_designChart = new DesignChart;
    m_tabs->addTab(m_designChart, tr("Loss against &N"));
    connect(m_designChart, &DesignChart::designsChanged, this, &MainWindow::updateDesignOffer);
    m_familiesChart = new FamiliesChart;
    m_tabs->addTab(m_familiesChart, tr("&Families"));
    m_verificationChart = new VerificationChart;
    m_tabs->addTab(m_verificationChart, tr("&Verification"));
    m_coppsPanel = new CoppsPanel;
    m_tabs->addTab(m_coppsPanel, tr("&Copps estimator"));
    // The Departure tab: the departure panel takes the vehicle of every valid result.
    auto* departurePanel = new DeparturePanel;
    m_tabs->addTab(departurePanel, tr("&Departure"));
    auto feedDeparture = [this, departurePanel] {
        const model::WorkbenchResults& r = m_model->results();
        if (r.inputsValid)
            departurePanel->setVehicle(r.problem, r.settings.bodyKey, r.settings.units);
    };
    connect(m_model, &model::WorkbenchModel::resultsChanged, departurePanel, feedDeparture);
    feedDeparture();
    m_table = new ScheduleTable;
    m_table->setObjectName(QStringLiteral("scheduleTable"));
    m_tabs->addTab(m_table, tr("Schedule &table"));
    connect(m_tabs, &QTabWidget::currentChanged, this, [this] {
        if (m_tableDirty && m_tabs->currentWidget() == m_table) {
            m_forceTable = true;
            updateTable();
            m_forceTable = false;
        }
    });

    QSplitter* vertical = splitter(Qt::Vertical, "mainSplitter", top, m_tabs, 1, 1);

    m_problem = new QLabel;
    m_problem->setObjectName(QStringLiteral("problemLabel"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("QLabel { background: #fdecea; color: #8a1c12; border: 1px solid #e6a39b;"
                                            " border-radius: 3px; padding: 4px 8px; }"));
    m_problem->setVisible(false);

    m_designOffer = new QPushButton;
    m_designOffer->setObjectName(QStringLiteral("designOfferButton"));
    m_designOffer->setVisible(false);
    connect(m_designOffer, &QPushButton::clicked, this, [this] { openDesign(m_model->settings().burns); });

    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 0);
    auto* banner = new QHBoxLayout;
    banner->addWidget(m_problem, 1);
    banner->addWidget(m_designOffer, 0, Qt::AlignVCenter);
    layout->addLayout(banner);
    layout->addWidget(vertical, 1);
    setCentralWidget(central);

    m_headline = new QLabel;
    m_headline->setObjectName(QStringLiteral("headline"));
    m_headline->setTextInteractionFlags(Qt::TextSelectableByMouse);
    statusBar()->addWidget(m_headline, 1);
    m_bestButton = new QToolButton;
    m_bestButton->setObjectName(QStringLiteral("bestBurnsButton"));
    m_bestButton->setVisible(false);
    m_bestButton->setToolTip(tr("Switch to the N with the least gravity loss that meets the required transfer time "
                                "with every burn short (Singleton section 4.3)"));
    connect(m_bestButton, &QToolButton::clicked, this, &MainWindow::switchToBestBurns);
    statusBar()->addPermanentWidget(m_bestButton);
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("backgroundProgress"));
    m_progress->setMaximumWidth(260);
    m_progress->setTextVisible(true);
    m_progress->setVisible(false);
    statusBar()->addPermanentWidget(m_progress);
    resize(1600, 1000);
}

void MainWindow::buildActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAct = file->addAction(tr("&New (Appendix B case)"), this, &MainWindow::newSession);
    newAct->setShortcut(QKeySequence::New);
    QAction* openAct = file->addAction(tr("&Open session\u2026"), this, &MainWindow::openDialog);
    openAct->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    QMenu* presets = file->addMenu(tr("&Presets"));
    presets->setToolTipsVisible(true);
    const QDir presetDir(QStringLiteral(":/perigee/presets"));
    for (const QString& entry : presetDir.entryList({QStringLiteral("*.perigee")}, QDir::Files, QDir::Name)) {
        // "lunar-transfer.perigee" -> "Lunar transfer"
        QString name = QFileInfo(entry).completeBaseName().replace(QLatin1Char('-'), QLatin1Char(' '));
        name[0] = name[0].toUpper();
        if (name == QLatin1String("Appendix b"))
            name = tr("Appendix B (Singleton 1971)");
        const QString path = presetDir.filePath(entry);
        QAction* act = presets->addAction(name, this, [this, path, name] {
            if (!maybeDiscard())
                return;
            const QString error = openPreset(path, name);
            if (!error.isEmpty())
                showMessage(error, true);
        });
        act->setToolTip(tr("Open the %1 preset as a new, untitled session").arg(name));
    }
    presets->setEnabled(!presets->isEmpty());
    QAction* saveAct = file->addAction(tr("&Save session"), this, [this] { saveDialog(false); });
    saveAct->setShortcut(QKeySequence::Save);
    QAction* saveAsAct = file->addAction(tr("Save session &as\u2026"), this, [this] { saveDialog(true); });
    saveAsAct->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* figAct = file->addAction(tr("Export &figure\u2026"), this, &MainWindow::exportFigureDialog);
    figAct->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    file->addAction(tr("Export all figures to &folder\u2026"), this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export every figure and the schedule"));
        if (!dir.isEmpty()) {
            const QString error = exportAll(dir);
            showMessage(error.isEmpty() ? tr("Exported every figure and the schedule to %1").arg(dir) : error, !error.isEmpty());
        }
    });
    file->addAction(tr("Export schedule as &CSV\u2026"), this, [this] { exportScheduleDialog(io::ReportFormat::Csv); });
    file->addAction(tr("Export schedule as &JSON\u2026"), this, [this] { exportScheduleDialog(io::ReportFormat::Json); });
    file->addSeparator();
    QAction* quitAct = file->addAction(tr("&Quit"), this, &QWidget::close);
    quitAct->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undoAct = m_undo->createUndoAction(this, tr("&Undo"));
    undoAct->setShortcut(QKeySequence::Undo);
    QAction* redoAct = m_undo->createRedoAction(this, tr("&Redo"));
    redoAct->setShortcut(QKeySequence::Redo);
    edit->addAction(undoAct);
    edit->addAction(redoAct);
    edit->addSeparator();
    QAction* copyAct = edit->addAction(tr("&Copy schedule table"), this, &MainWindow::copySchedule);
    copyAct->setShortcut(QKeySequence::Copy);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());
    QAction* units = view->addAction(tr("Toggle &units SI / thesis"), this, [this] {
        io::WorkbenchSettings next = m_model->settings();
        next.units = next.units == UnitSystem::SI ? UnitSystem::Thesis : UnitSystem::SI;
        applySettings(next, ParameterPanel::UnitsField, tr("Change units"));
    });
    units->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_U));
    for (int i = 0; i < m_tabs->count(); ++i) {
        QAction* tab = view->addAction(m_tabs->tabText(i).remove(QLatin1Char('&')), this, [this, i] { m_tabs->setCurrentIndex(i); });
        tab->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + i)));
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Quantities: \u03BB, T_s, Tb_max, C3"), this, [this] {
        QMessageBox::information(this, tr("The quantities"), quantitiesHelp());
    });
    QAction* whatsThis = QWhatsThis::createAction(this);
    help->addAction(whatsThis);
    help->addAction(tr("&About Perigee"), this, [this] {
        QMessageBox::about(this, tr("About Perigee"),
                           tr("<b>Perigee %1</b><p>Optimal N-burn perigee-propulsion escape, after R. L. Singleton, "
                              "<i>Optimal N-Burn Multiorbit Injection</i> (MIT, 1971), and E. M. Copps, <i>Time to go "
                              "and Delta-v</i> (MIT, 1965).</p>")
                               .arg(QApplication::applicationVersion()));
    });

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->addAction(openAct);
    bar->addAction(saveAct);
    bar->addSeparator();
    bar->addAction(undoAct);
    bar->addAction(redoAct);
    bar->addSeparator();
    bar->addAction(figAct);
    bar->addAction(copyAct);
    rebuildRecentMenu();
}

QList<PlotBase*> MainWindow::plotWidgets() const
{
    QList<PlotBase*> list{m_scheduleChart, m_orbitView};
    list << m_tradeoffChart;
    list << m_familiesChart;
    list << m_verificationChart;
    list << m_coppsPanel;
    list << m_designChart;
    return list;
}

QList<QPair<QString, QCustomPlot*>> MainWindow::figures() const
{
    QList<QPair<QString, QCustomPlot*>> list;
    for (PlotBase* widget : plotWidgets()) {
        const QList<QCustomPlot*> plots = widget->plots();
        const QStringList names = widget->plotNames();
        for (int i = 0; i < plots.size() && i < names.size(); ++i)
            list.append({names[i], plots[i]});
    }
    return list;
}

void MainWindow::applySettings(const io::WorkbenchSettings& settings, int field, const QString& text)
{
    if (settings == m_model->settings())
        return;
    m_undo->push(new SettingsCommand(m_model, m_model->settings(), settings, field, text));
}

void MainWindow::onSettingsChanged()
{
    const UnitSystem units = m_model->settings().units;
    if (units != m_shownUnits) {
        m_shownUnits = units;
        for (PlotBase* plot : plotWidgets())
            plot->setUnits(units);
    }
    updateTitle();
}

void MainWindow::onResultsChanged()
{
    const model::WorkbenchResults& r = m_model->results();
    const QString problem = m_model->problemText();
    m_problem->setText(problem);
    m_problem->setVisible(!problem.isEmpty());
    if (r.inputsValid)
        m_designChart->setCase(r.problem, r.settings.target().c3(), r.settings.burns);
    else
        m_designChart->clearCase(tr("No design: %1").arg(problem));
    updateDesignOffer();
    m_headline->setText(m_model->headline());
    const std::optional<int> better = m_model->betterBurns();
    if (better)
        m_bestButton->setText(tr("Use N = %1").arg(*better));
    m_bestButton->setVisible(better.has_value());
    const bool timed = r.settings.mode == io::ScheduleMode::FixedTransferTime;
    m_tradeoffChart->setRequiredTransferTime(timed ? std::optional<double>(r.settings.transferTime) : std::nullopt);
    // Only on a change: setting a style sheet re-polishes the label and repaints around it.
    const QString headlineStyle = r.scheduleOk ? QString() : QStringLiteral("color: #8a1c12;");
    if (m_headline->styleSheet() != headlineStyle)
        m_headline->setStyleSheet(headlineStyle);
    showPlan(m_presenter.planResults(r, m_model->lastValid()));
    updateTable();
}

void MainWindow::onBackgroundResults()
{
    showPlan(m_presenter.planBackground(m_model->results()));
}

void MainWindow::showPlan(const ViewPlan& plan)
{
    const model::WorkbenchResults& r = m_model->results();
    const std::optional<model::WorkbenchResults>& lastValid = m_model->lastValid();
    const UnitSystem units = r.settings.units;
    // The results a view draws; null when it keeps what it shows or is emptied.
    auto from = [&](Source source) -> const model::WorkbenchResults* {
        if (source == Source::Current)
            return &r;
        if (source == Source::LastValid && lastValid)
            return &*lastValid;
        return nullptr;
    };
    auto dim = [](PlotBase* view, const std::optional<bool>& stale) {
        if (stale)
            view->setStale(*stale);
    };

    if (const model::WorkbenchResults* s = from(plan.schedule)) {
        m_scheduleChart->setSchedule(s->problem, *s->schedule.schedule, units);
        // The integrated arcs belong to the old inputs: drop them (they return from the worker).
        if (!m_orbitView->burnArcCurves().isEmpty())
            m_orbitView->setTrajectory({});
        m_orbitView->setGeometry(s->problem, *s->schedule.schedule, units);
    } else if (plan.schedule == Source::Nothing) {
        m_scheduleChart->clear();
        m_orbitView->clear();
    }
    if (plan.trajectory)
        m_orbitView->setTrajectory(r.trajectory);
    dim(m_scheduleChart, plan.scheduleStale);
    dim(m_orbitView, plan.scheduleStale);

    if (const model::WorkbenchResults* f = from(plan.tradeoffFamily))
        m_tradeoffChart->setFamily(f->tradeoff, units);
    else if (plan.tradeoffFamily == Source::Nothing)
        m_tradeoffChart->clear();
    if (const model::WorkbenchResults* p = from(plan.tradeoffPoint))
        m_tradeoffChart->setCurrentPoint(p->settings.burns, p->schedule.schedule->transferTime, p->schedule.schedule->gravityLoss);
    else if (plan.tradeoffPoint == Source::Nothing)
        m_tradeoffChart->clearCurrentPoint();
    dim(m_tradeoffChart, plan.tradeoffStale);

    if (plan.families)
        m_familiesChart->setData(*plan.families, units);
    dim(m_familiesChart, plan.familiesStale);

    if (const model::WorkbenchResults* v = from(plan.verification))
        m_verificationChart->setResults(v->problem, *v->schedule.schedule, v->verification, units);
    else if (plan.verification == Source::Nothing)
        m_verificationChart->clear(tr("No verification: the current inputs have no valid schedule to integrate."));
    dim(m_verificationChart, plan.verificationStale);

    if (const model::WorkbenchResults* c = from(plan.copps))
        m_coppsPanel->setSchedule(c->problem, *c->schedule.schedule, c->settings.coppsBurn, units);
    else if (plan.copps == Source::Nothing)
        m_coppsPanel->clearVehicle();
    dim(m_coppsPanel, plan.coppsStale);
}

void MainWindow::openDesign(int burns)
{
    m_designChart->selectBurns(burns);
    m_tabs->setCurrentWidget(m_designChart);
}

void MainWindow::updateDesignOffer()
{
    // Where Singleton's schedule breaks the short-burn limit, the integrated design still
    // answers: offer it beside the banner, with its loss once designed.
    const model::WorkbenchResults& r = m_model->results();
    const int n = r.settings.burns;
    const bool longBurns = r.inputsValid && !r.scheduleOk && r.schedule.schedule && !r.schedule.schedule->shortBurnOk &&
                           n >= 1 && n <= limits::maxDesignBurns;
    m_designOffer->setVisible(longBurns);
    if (!longBurns) {
        m_designOffer->setText({});
        return;
    }
    const UnitSystem u = r.settings.units;
    const model::DesignSweepPoint* point = m_designChart->currentPoint(n);
    QString text;
    if (!point)
        text = tr("Designing N = %1 on the integrated trajectory… (open)").arg(n);
    else if (point->design.ok())
        text = tr("Designed instead: N = %1 loses %2 (open)").arg(n).arg(plotstyle::quantity(point->design.gravityLoss, u, Quantity::Speed, 1));
    else
        text = tr("No N = %1 design: %2 (open)").arg(n).arg(point->error.isEmpty() ? model::reasonText(point->design.reason, u) : point->error);
    m_designOffer->setText(text);
    m_designOffer->setToolTip(tr("Robbins' loss needs burns shorter than Tb_max; the finite-burn design optimises the integrated "
                                 "trajectory for any burn length. Opens the loss-against-N view on N = %1.")
                                  .arg(n));
}

bool MainWindow::switchToBestBurns()
{
    const std::optional<int> better = m_model->betterBurns();
    if (!better)
        return false;
    io::WorkbenchSettings next = m_model->settings();
    next.burns = *better;
    applySettings(next, -1, tr("Use the best N for T_s"));
    return true;
}

void MainWindow::onBusy(bool busy)
{
    m_progress->setVisible(busy);
    if (busy) {
        m_progress->setRange(0, 0);
        m_progress->setFormat(tr("computing\u2026"));
    }
}

void MainWindow::updateTable()
{
    const auto& last = m_model->lastValid();
    m_table->setEnabled(m_model->results().scheduleOk);
    m_tableDirty = !m_table->isVisible() && !m_forceTable;
    if (m_tableDirty)
        return; // filled when its tab is shown
    m_table->scheduleModel()->setSchedule(last ? last->schedule.schedule : std::nullopt, m_model->settings().units);
}

QByteArray MainWindow::scheduleTsv() const
{
    const auto& last = m_model->lastValid();
    if (!m_model->results().scheduleOk || !last)
        return {};
    return io::scheduleTsvText(last->problem, *last->schedule.schedule, m_model->settings().units);
}

void MainWindow::copySchedule()
{
    const QByteArray tsv = scheduleTsv();
    if (tsv.isEmpty()) {
        showMessage(tr("Nothing to copy: there is no valid schedule for the current inputs."), true);
        return;
    }
    auto* mime = new QMimeData;
    mime->setText(QString::fromUtf8(tsv));
    mime->setData(QStringLiteral("text/tab-separated-values"), tsv);
    QApplication::clipboard()->setMimeData(mime);
    statusBar()->showMessage(tr("Copied the schedule table (tab-separated) to the clipboard"), 4000);
}

QString MainWindow::exportSchedule(const QString& path, io::ReportFormat format) const
{
    const model::WorkbenchResults& r = m_model->results();
    if (!r.scheduleOk)
        return tr("There is no valid schedule to export: %1").arg(m_model->problemText());
    const Schedule& s = *r.schedule.schedule;
    return writeBytes(path, format == io::ReportFormat::Json ? io::scheduleJsonText(r.problem, s, r.settings.units)
                                                             : io::scheduleCsvText(r.problem, s, r.settings.units));
}

QByteArray MainWindow::figureData(const QString& stem) const
{
    const model::WorkbenchResults& r = m_model->results();
    const UnitSystem u = r.settings.units;
    if (!r.inputsValid)
        return {};
    if (stem == QLatin1String("schedule") || stem == QLatin1String("orbit")) {
        if (!r.scheduleOk)
            return {};
        if (stem == QLatin1String("schedule"))
            return io::scheduleCsvText(r.problem, *r.schedule.schedule, u);
        if (r.trajectory.empty())
            return {};
        QByteArray out = io::trajectoryCsvHeader(u);
        for (const TrajectorySample& sample : r.trajectory)
            out += io::trajectoryCsvRow(r.settings.steering, sample, u);
        return out;
    }
    if (stem == QLatin1String("tradeoff"))
        return r.tradeoff.curves.empty() ? QByteArray() : io::tradeoffCsvText(r.problem, r.tradeoff, u);
    if (stem == QLatin1String("verification"))
        return r.scheduleOk && !r.verification.empty() ? io::verifyCsvText(r.problem, *r.schedule.schedule, r.verification, u)
                                                       : QByteArray();
    if (stem == QLatin1String("design-loss")) {
        // The designs plotted, as perigee-cli design --format csv writes them.
        if (!m_designChart->isCurrent() || m_designChart->sweep()->points().empty())
            return {};
        io::DesignReport report;
        report.c3 = m_designChart->sweep()->request().c3;
        for (const auto& [n, point] : m_designChart->sweep()->points())
            if (point.error.isEmpty())
                report.designs.push_back(point.design);
        return io::designCsvText(m_designChart->sweep()->request().problem, report, u);
    }
    if (stem == QLatin1String("copps-meter"))
        return m_coppsPanel->meter().empty() ? QByteArray() : io::meterCsvText(m_coppsPanel->meter(), u);
    if (stem.startsWith(QLatin1String("families-")))
        return r.families ? io::familiesCsvText(r.problem, *r.families, u,
                                                stem.endsWith(QLatin1String("-vs-dv1")) ? io::FamiliesFigures::Scan
                                                                                       : io::FamiliesFigures::ByBurns)
                          : QByteArray();
    return {};
}

QString MainWindow::exportFigureTo(const QString& stem, const QString& path, FigureFormat format,
                                   const FigureExportOptions& options) const
{
    for (const auto& [name, plot] : figures())
        if (name == stem)
            return exportFigure(plot, path, format, options);
    return tr("There is no figure called '%1'").arg(stem);
}

QString MainWindow::exportAll(const QString& dirPath, const QSize& figureSize)
{
    QDir dir(dirPath);
    if (!dir.exists() && !QDir().mkpath(dirPath))
        return tr("Cannot create the folder %1").arg(dirPath);
    m_model->waitForBackground();
    m_designChart->waitForSweep();
    m_coppsPanel->waitForResults();
    QApplication::processEvents();
    QStringList errors;
    for (const auto& [name, plot] : figures()) {
        for (FigureFormat format : {FigureFormat::Png, FigureFormat::Pdf}) {
            FigureExportOptions options;
            options.width = figureSize.width();
            options.height = figureSize.height();
            options.resolution = 96.0;
            const QString error = exportFigure(plot, dir.filePath(name + QLatin1Char('.') + toString(format)), format, options);
            if (!error.isEmpty())
                errors << error;
        }
    }
    for (auto [format, suffix] : {std::pair{io::ReportFormat::Csv, "csv"}, std::pair{io::ReportFormat::Json, "json"}}) {
        const QString error = exportSchedule(dir.filePath(QStringLiteral("schedule.") + QLatin1String(suffix)), format);
        if (!error.isEmpty())
            errors << error;
    }
    // Beside each figure, the data it plots (schedule.csv is the schedule's, written above).
    for (const auto& [name, plot] : figures()) {
        Q_UNUSED(plot);
        if (name == QLatin1String("schedule"))
            continue;
        const QByteArray plotted = figureData(name);
        if (!plotted.isEmpty())
            if (const QString error = writeBytes(dir.filePath(name + QStringLiteral(".csv")), plotted); !error.isEmpty())
                errors << error;
    }
    return errors.join(QLatin1Char('\n'));
}

QString MainWindow::openSession(const QString& path)
{
    const io::SessionLoad load = io::loadSession(path);
    if (!load.ok)
        return load.error; // nothing changed
    m_model->setSettings(load.settings);
    m_undo->clear();
    m_undo->setClean();
    m_currentFile = path;
    m_presetName.clear();
    setCleanState();
    addRecent(path);
    updateTitle();
    if (!load.warnings.isEmpty())
        showMessage(load.warnings.join(QLatin1Char('\n')), false);
    return {};
}

QString MainWindow::openPreset(const QString& path, const QString& name)
{
    const io::SessionLoad load = io::loadSession(path);
    if (!load.ok)
        return load.error;
    m_model->setSettings(load.settings);
    m_undo->clear();
    m_currentFile.clear();
    m_presetName = name;
    setCleanState();
    updateTitle();
    return {};
}

QString MainWindow::saveSession(const QString& path)
{
    QString error;
    if (!io::saveSession(path, m_model->settings(), &error))
        return error;
    m_currentFile = path;
    m_presetName.clear();
    m_undo->setClean();
    setCleanState();
    addRecent(path);
    updateTitle();
    return {};
}

void MainWindow::setCleanState()
{
    m_cleanSettings = m_model->settings();
    m_discarded = false;
}

bool MainWindow::isModified() const { return !m_undo->isClean(); }

bool MainWindow::maybeDiscard()
{
    if (!isModified() || !m_options.confirmDiscard)
        return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
                                              tr("The session has unsaved changes. Save them first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return saveDialog(false);
    m_discarded = answer == QMessageBox::Discard;
    return m_discarded;
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::ShortcutOverride && isWindowShortcut(*static_cast<QKeyEvent*>(event))) {
        // Left unaccepted, the key goes to the window's action rather than to the field (a line
        // edit takes Ctrl+U as "delete the line", Ctrl+E as "end of line", Ctrl+Z as its own undo).
        event->ignore();
        return true;
    }
    return QMainWindow::eventFilter(watched, event);
}

bool MainWindow::isWindowShortcut(const QKeyEvent& key) const
{
    // Copy, cut, paste and select-all stay the field's: with a field focused they edit its text.
    for (QKeySequence::StandardKey editing : {QKeySequence::Copy, QKeySequence::Cut, QKeySequence::Paste, QKeySequence::SelectAll})
        if (key.matches(editing))
            return false;
    if (key.matches(QKeySequence::Undo) || key.matches(QKeySequence::Redo))
        return true; // every binding of undo and redo, not only the action's first
    const QKeySequence pressed(key.keyCombination());
    for (const QAction* action : findChildren<QAction*>())
        if (action->isEnabled() && action->shortcuts().contains(pressed))
            return true;
    return false;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeDiscard()) {
        event->ignore();
        return;
    }
    if (m_options.useSettings)
        storeToSettings();
    event->accept();
}

void MainWindow::updateTitle()
{
    // The file the clean state came from; without one, what that state is.
    const QString name = !m_currentFile.isEmpty()                     ? QFileInfo(m_currentFile).fileName()
                         : m_cleanSettings == io::appendixBSettings() ? tr("Appendix B case")
                         : !m_presetName.isEmpty()                    ? tr("%1 (preset)").arg(m_presetName)
                                                                      : tr("Untitled session");
    setWindowTitle(tr("%1[*] \u2014 Perigee").arg(name));
    setWindowModified(isModified());
}

void MainWindow::addRecent(const QString& path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    m_recent.removeAll(absolute);
    m_recent.prepend(absolute);
    while (m_recent.size() > maxRecentFiles)
        m_recent.removeLast();
    rebuildRecentMenu();
    if (m_options.useSettings)
        QSettings().setValue(QLatin1String(settingsRecent), m_recent);
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    for (int i = 0; i < m_recent.size(); ++i) {
        const QString path = m_recent[i];
        QAction* act = m_recentMenu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()), this, [this, path] {
            if (!maybeDiscard())
                return;
            const QString error = openSession(path);
            if (!error.isEmpty())
                showMessage(error, true);
        });
        act->setToolTip(path);
    }
    m_recentMenu->setEnabled(!m_recent.isEmpty());
}

void MainWindow::restoreFromSettings()
{
    QSettings settings;
    const QVariant geometry = settings.value(QLatin1String(settingsGeometry));
    if (geometry.isValid() && !restoreGeometry(geometry.toByteArray()))
        qWarning("perigee: ignoring the stored window geometry: it is not valid");
    const QVariant state = settings.value(QLatin1String(settingsState));
    if (state.isValid() && !restoreState(state.toByteArray()))
        qWarning("perigee: ignoring the stored window layout: it is not valid");
    const QVariant recent = settings.value(QLatin1String(settingsRecent));
    if (recent.isValid()) {
        if (recent.canConvert<QStringList>())
            for (const QString& path : recent.toStringList())
                if (!path.isEmpty() && m_recent.size() < maxRecentFiles)
                    m_recent << path;
        rebuildRecentMenu();
    }
    const QVariant last = settings.value(QLatin1String(settingsLastSession));
    if (last.isValid()) {
        const io::SessionLoad load = io::sessionFromJson(last.toByteArray());
        if (load.ok) {
            m_model->setSettings(load.settings);
            const QString file = settings.value(QLatin1String(settingsLastFile)).toString();
            if (!file.isEmpty() && QFileInfo::exists(file))
                m_currentFile = file;
        } else
            qWarning("perigee: ignoring the stored last session: %s", qPrintable(load.error));
    }
}

void MainWindow::storeToSettings() const
{
    QSettings settings;
    settings.setValue(QLatin1String(settingsGeometry), saveGeometry());
    settings.setValue(QLatin1String(settingsState), saveState());
    const bool keepCurrent = !m_discarded || !isModified();
    settings.setValue(QLatin1String(settingsLastSession), io::sessionToJson(keepCurrent ? m_model->settings() : m_cleanSettings));
    settings.setValue(QLatin1String(settingsLastFile), m_currentFile);
    settings.setValue(QLatin1String(settingsRecent), m_recent);
}

void MainWindow::newSession()
{
    if (!maybeDiscard())
        return;
    m_model->setSettings(io::appendixBSettings());
    m_undo->clear();
    m_currentFile.clear();
    m_presetName.clear();
    setCleanState();
    updateTitle();
}

void MainWindow::openDialog()
{
    if (!maybeDiscard())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QString(), tr("Perigee sessions (*.perigee);;All files (*)"));
    if (path.isEmpty())
        return;
    const QString error = openSession(path);
    if (!error.isEmpty())
        showMessage(tr("Could not open the session; nothing was changed.\n\n%1").arg(error), true);
}

bool MainWindow::saveDialog(bool saveAs)
{
    QString path = m_currentFile;
    if (saveAs || path.isEmpty()) {
        path = QFileDialog::getSaveFileName(this, tr("Save session"), path, tr("Perigee sessions (*.perigee)"));
        if (path.isEmpty())
            return false;
        if (QFileInfo(path).suffix().isEmpty())
            path += QStringLiteral(".perigee");
    }
    const QString error = saveSession(path);
    if (!error.isEmpty()) {
        showMessage(error, true);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
}

void MainWindow::exportFigureDialog()
{
    const auto figs = figures();
    QStringList stems;
    int viewed = -1;
    // The figure being viewed: the current tab's first plot.
    const auto* tab = qobject_cast<PlotBase*>(m_tabs->currentWidget());
    for (const auto& [stem, plot] : figs) {
        if (tab && !tab->plots().isEmpty() && plot == tab->plots().constFirst())
            viewed = static_cast<int>(stems.size());
        stems << stem;
    }
    FigureExportDialog dialog(stems, viewed, this);
    if (dialog.exec() != QDialog::Accepted || dialog.figure().isEmpty())
        return;
    QString path = QFileDialog::getSaveFileName(this, tr("Export figure"), dialog.suggestedFileName(), dialog.fileFilter());
    if (path.isEmpty())
        return;
    path = withFigureSuffix(path, dialog.format());
    QString error = exportFigureTo(dialog.figure(), path, dialog.format(), dialog.options());
    // Beside it, the data it plots: tradeoff.png -> tradeoff.csv.
    const QByteArray plotted = figureData(dialog.figure());
    const QString dataPath = figureDataPath(path);
    if (error.isEmpty() && !plotted.isEmpty())
        error = writeBytes(dataPath, plotted);
    if (!error.isEmpty())
        showMessage(error, true);
    else
        statusBar()->showMessage(plotted.isEmpty() ? tr("Exported %1").arg(path) : tr("Exported %1 and its data, %2").arg(path, dataPath), 4000);
}

void MainWindow::exportScheduleDialog(io::ReportFormat format)
{
    const bool json = format == io::ReportFormat::Json;
    QString path = QFileDialog::getSaveFileName(this, tr("Export schedule"), json ? QStringLiteral("schedule.json") : QStringLiteral("schedule.csv"),
                                                json ? tr("JSON (*.json)") : tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    const QString error = exportSchedule(path, format);
    if (!error.isEmpty())
        showMessage(error, true);
    else
        statusBar()->showMessage(tr("Exported %1").arg(path), 4000);
}

void MainWindow::showMessage(const QString& text, bool error)
{
    // A hidden window (a session opened from the command line before the window shows) has no
    // box to show: the status bar keeps the text for when it does.
    if (!m_options.messageBoxes || !isVisible()) {
        if (error)
            qWarning("perigee: %s", qPrintable(text));
        else
            qInfo("perigee: %s", qPrintable(text));
        statusBar()->showMessage(text, 8000);
        return;
    }
    if (error)
        QMessageBox::warning(this, tr("Perigee"), text);
    else
        QMessageBox::information(this, tr("Perigee"), text);
}

} // namespace perigee::widgets

#include "perigee/widgets/mainwindow.h"

#include "perigee/base/limits.h"
#include "perigee/model/designwithin.h"
#include "perigee/model/reasontext.h"
#include "perigee/widgets/coppspanel.h"
#include "perigee/widgets/departurepanel.h"
#include "perigee/widgets/designchart.h"
#include "perigee/widgets/designtimechart.h"
#include "perigee/widgets/familieschart.h"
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
#include <QDockWidget>
#include <QFile>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMessageBox>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace perigee::widgets {

namespace {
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
    buildParameterDock();
    m_scheduleChart = new ScheduleChart;
    m_orbitView = new OrbitView;
    QSplitter* top = splitter(Qt::Horizontal, "topSplitter", m_scheduleChart, m_orbitView, 3, 2);
    buildTabs();
    QSplitter* vertical = splitter(Qt::Vertical, "mainSplitter", top, m_tabs, 1, 1);
    buildBanner(vertical);
    buildStatusBar();
    resize(1600, 1000);
}

void MainWindow::buildParameterDock()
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
}

void MainWindow::buildTabs()
{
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
    connect(m_designChart->timeChart(), &DesignTimeChart::useBurns, this, [this](int burns) {
        io::WorkbenchSettings next = m_model->settings();
        next.burns = burns;
        applySettings(next, -1, tr("Use the best N within the required total time"));
        m_designChart->selectBurns(burns);
    });
    buildWhichNTab();
    m_familiesChart = new FamiliesChart;
    m_tabs->addTab(m_familiesChart, tr("&Families"));
    m_verificationChart = new VerificationChart;
    m_tabs->addTab(m_verificationChart, tr("&Verification"));
    m_coppsPanel = new CoppsPanel;
    m_tabs->addTab(m_coppsPanel, tr("&Copps estimator"));
    // The Departure tab: the departure panel takes the vehicle and target of every valid result.
    m_departurePanel = new DeparturePanel;
    m_tabs->addTab(m_departurePanel, tr("&Departure"));
    auto feedDeparture = [this] {
        const model::WorkbenchResults& r = m_model->results();
        if (r.inputsValid)
            m_departurePanel->setWorkbench(r.problem, r.settings);
    };
    connect(m_model, &model::WorkbenchModel::resultsChanged, m_departurePanel, feedDeparture);
    // A departure edit alone changes no result: the model says it with settingsChanged only.
    connect(m_model, &model::WorkbenchModel::settingsChanged, m_departurePanel, feedDeparture);
    connect(m_departurePanel, &DeparturePanel::settingsEdited, this, [this](const io::DepartureSettings& departure, int field) {
        io::WorkbenchSettings next = m_model->settings();
        next.departure = departure;
        applySettings(next, field, tr("Change departure"));
    });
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
}

void MainWindow::buildBanner(QWidget* views)
{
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
    m_designWithin = new model::DesignWithin(this);
    connect(m_designWithin, &model::DesignWithin::finished, this, &MainWindow::updateDesignOffer);

    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 0);
    auto* banner = new QHBoxLayout;
    banner->addWidget(m_problem, 1);
    banner->addWidget(m_designOffer, 0, Qt::AlignVCenter);
    layout->addLayout(banner);
    layout->addWidget(views, 1);
    setCentralWidget(central);
}

void MainWindow::buildStatusBar()
{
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
    // The departure panel takes its units with the vehicle, so it is not among plotWidgets.
    QList<PlotBase*> widgets = plotWidgets();
    widgets << m_departurePanel;
    for (PlotBase* widget : widgets) {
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
        m_designChart->setCase(r.problem, r.settings.target(), r.settings.burns);
    else
        m_designChart->clearCase(tr("No design: %1").arg(problem));
    updateDesignOffer();
    updateWhichN();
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
    const bool timed = r.settings.mode == io::ScheduleMode::FixedTransferTime;
    if (!longBurns || !timed)
        m_designWithin->cancel();
    m_designOffer->setVisible(longBurns);
    if (!longBurns) {
        m_designOffer->setText({});
        return;
    }
    const UnitSystem u = r.settings.units;
    const model::DesignSweepPoint* point = m_designChart->currentPoint(n);
    QString text;
    if (timed)
        text = designWithinOffer(r);
    else if (!point)
        text = tr("Designing N = %1 on the integrated trajectory… (open)").arg(n);
    else if (point->design.ok())
        text = tr("Designed instead: N = %1 loses %2 (open)").arg(n).arg(plotstyle::quantity(point->design.gravityLoss, u, Quantity::Speed, 1));
    else
        text = tr("No N = %1 design: %2 (open)").arg(n).arg(model::reasonText(point->error.empty() ? point->design.reason : point->error, u));
    m_designOffer->setText(text);
    const QString within = timed ? tr(", here within a total time (burns included) of the required T_s") : QString();
    m_designOffer->setToolTip(tr("Robbins' loss needs burns shorter than Tb_max; the finite-burn design optimises the integrated "
                                 "trajectory for any burn length%2. Opens the loss-against-N view on N = %1.")
                                  .arg(n)
                                  .arg(within));
}

// Required-T_s mode: N burns designed within a total time of T_s, on a background job. The
// design's total time runs from burn 1's ignition to the end of burn N, so it holds the burns
// as well as the coasts Singleton's T_s sums: a design within it meets the required coast time.
QString MainWindow::designWithinOffer(const model::WorkbenchResults& r)
{
    const int n = r.settings.burns;
    const UnitSystem u = r.settings.units;
    m_designWithin->start({r.problem, r.settings.target(), n, r.settings.transferTime});
    const QString required = plotstyle::quantity(r.settings.transferTime, u, Quantity::Hours, 1);
    const std::optional<model::DesignWithinAnswer>& answer = m_designWithin->answer();
    if (!answer)
        return tr("Designing N = %1 to meet T_s = %2… (open)").arg(n).arg(required);
    const DesignResult& d = answer->design;
    if (answer->error.empty() && d.ok())
        return tr("Designed instead: N = %1 loses %2 in %3 (open)")
            .arg(n)
            .arg(plotstyle::quantity(d.gravityLoss, u, Quantity::Speed, 1), plotstyle::quantity(d.totalTime, u, Quantity::Hours, 1));
    return tr("No N = %1 design within T_s = %2: %3 (open)")
        .arg(n)
        .arg(required, model::reasonTextWithinTransferTime(answer->error.empty() ? d.reason : answer->error, u));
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

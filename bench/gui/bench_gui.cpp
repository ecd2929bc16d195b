// Slider change to replotted: one V_inf slider step of the real main window, offscreen, until
// the schedule, orbit and tradeoff plots have all finished their replot. Includes the
// synchronous model work (schedule, N ranges, coarse tradeoff family). Target: < 16 ms.
#include "perigee/io/session.h"
#include "perigee/model/designsweep.h"
#include "perigee/widgets/mainwindow.h"
#include "perigee/widgets/orbitview.h"
#include "perigee/widgets/parameterpanel.h"
#include "perigee/widgets/schedulechart.h"
#include "perigee/widgets/tradeoffchart.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QHash>
#include <QSlider>
#include <QTest>

using namespace perigee::model;
using namespace perigee::widgets;

class BenchWorkbench : public QObject {
    Q_OBJECT
private slots:
    void sliderChangeToReplotted()
    {
        MainWindow::Options options;
        options.useSettings = false;
        options.confirmDiscard = false;
        options.messageBoxes = false;
        MainWindow window(options);
        window.model()->setBackgroundEnabled(false); // the heavy job runs on another thread anyway
        window.resize(1600, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCustomPlot* plots[] = {window.scheduleChart()->plot(), window.orbitView()->plot(), window.tradeoffChart()->plot()};
        int replotted = 0;
        for (QCustomPlot* p : plots)
            connect(p, &QCustomPlot::afterReplot, this, [&replotted] { ++replotted; });
        // Every plot in the window, to report which ones replot per change (hidden ones should not).
        QHash<QString, int> replotsByPlot;
        const QList<QCustomPlot*> all = window.findChildren<QCustomPlot*>();
        for (QCustomPlot* p : all)
            connect(p, &QCustomPlot::afterReplot, this, [&replotsByPlot, p] { ++replotsByPlot[p->objectName()]; });
        QSlider* slider = window.parameterPanel()->vinf()->slider();
        const int base = slider->value();
        int step = 0;
        QBENCHMARK {
            replotted = 0;
            // Alternate between neighbouring positions so every iteration is a real change.
            slider->setValue(base + 1 + (step++ % 40));
            while (replotted < 3)
                QCoreApplication::processEvents(QEventLoop::AllEvents);
        }
        // Where the time goes: QCustomPlot's own average replot time per plot.
        QStringList counts;
        for (auto it = replotsByPlot.cbegin(); it != replotsByPlot.cend(); ++it)
            counts << QStringLiteral("%1 %2").arg(it.key().isEmpty() ? QStringLiteral("?") : it.key()).arg(it.value());
        qInfo("replots over %d changes: %s", step, qPrintable(counts.join(QStringLiteral(", "))));
        qInfo("replot ms: schedule %.1f, orbit %.1f, tradeoff %.1f", plots[0]->replotTime(true), plots[1]->replotTime(true),
              plots[2]->replotTime(true));
    }

    // The synchronous model part alone (no widgets): what the 16 ms has to include.
    void modelRecompute()
    {
        WorkbenchModel model;
        model.setBackgroundEnabled(false);
        WorkbenchSettings s = model.settings();
        const double base = s.vinf;
        int step = 0;
        QBENCHMARK {
            s.vinf = base + 1.0 + (step++ % 40);
            model.setSettings(s);
        }
    }

    // The loss-against-N view's sweep, N = 1 to 10 on the thesis case (V_inf 5000
    // ft/s), from start() to the last point delivered to the GUI thread: the designs run on the
    // worker thread. Target: <= 1 s.
    void designSweepOneToTen()
    {
        DesignSweepRequest request;
        request.problem = perigee::io::appendixBSettings().problem();
        request.target = perigee::io::appendixBSettings().target();
        request.minBurns = 1;
        request.maxBurns = 10;
        request.options = sweepOptions();
        long evaluations = 0;
        QBENCHMARK {
            DesignSweep sweep;
            sweep.start(request);
            QVERIFY(sweep.waitForFinished(60000));
            QCOMPARE(static_cast<int>(sweep.points().size()), 10);
            evaluations = 0;
            for (const auto& [n, point] : sweep.points())
                evaluations += point.design.functionEvaluations;
        }
        qInfo("right-hand-side evaluations for N = 1..10: %ld", evaluations);
    }
};

QTEST_MAIN(BenchWorkbench)
#include "bench_gui.moc"

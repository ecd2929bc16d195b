#pragma once

#include "perigee/base/problem.h"
#include "perigee/singleton/model.h"
#include "perigee/singleton/verify.h"
#include "perigee/widgets/plotbase.h"

#include <QRectF>
#include <qcustomplot.h>

#include <vector>

class QCustomPlot;
class QCPCurve;

namespace perigee::widgets {

// The flight path in the style of Singleton Figure 1.1, at equal aspect (one km is as long on
// both axes, kept on every resize and export): the parking orbit (a circle, or an ellipse), the
// N-1 coast ellipses (coaxial, perigee on +x where every burn is centred, motion
// counter-clockwise) and the departure hyperbola from the analytic schedule; the burn arcs of
// an integrated trajectory drawn over them in another colour. Drag to pan, wheel to zoom: the
// perigee drift of each burn shows when zoomed in.
class OrbitView : public PlotBase {
    Q_OBJECT
public:
    explicit OrbitView(QWidget* parent = nullptr);

    using QWidget::setGeometry;
    // Same as setOrbits (the name the workbench brief uses).
    void setGeometry(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units);
    void setOrbits(const EscapeProblem& problem, const Schedule& schedule, UnitSystem units);
    // Integrated trajectory (perigee::verifySchedule's observer samples); burn arcs are the
    // runs of samples with thrusting = true. An empty vector removes the arcs.
    void setTrajectory(const std::vector<TrajectorySample>& samples);
    // A flight with no analytic schedule (a finite-burn design): the parking orbit and the
    // samples' burn arcs and coasts only.
    void setFlight(const EscapeProblem& problem, const std::vector<TrajectorySample>& samples, UnitSystem units);
    void clear();
    // Frames every curve again (after the user zoomed or panned), and frames them on every
    // change from then on. A pan or zoom is kept across changes until this (Home or a
    // double-click on the view).
    void resetView();
    bool isUserView() const { return m_userView; }

    QCustomPlot* plot() const { return m_plot; }
    QList<QCustomPlot*> plots() const override { return {m_plot}; }
    QStringList plotNames() const override { return {QStringLiteral("orbit")}; }

    QCPCurve* parkingCurve() const { return m_parking; }
    QList<QCPCurve*> coastCurves() const { return m_coasts; }
    QCPCurve* hyperbolaCurve() const { return m_hyperbola; }
    QList<QCPCurve*> burnArcCurves() const { return m_arcs; }
    QCPCurve* coastPathCurve() const { return m_coastPath; }
    // Display distance per pixel on x and on y (equal when the aspect is kept).
    double xScale() const;
    double yScale() const;

protected:
    void rebuild() override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void keepEqualAspect();
    void frameAll();
    bool updateInPlace();
    void fillOrbits();
    void fillParking(bool fullName);
    double burnCentroidAngle() const;
    void drawTrajectory();

    QCustomPlot* m_plot = nullptr;
    EscapeProblem m_problem;
    Schedule m_schedule;
    bool m_hasSchedule = false;
    bool m_parkingOnly = false;    // setFlight: the parking circle without a schedule
    std::vector<TrajectorySample> m_samples;
    QCPCurve* m_parking = nullptr;
    QList<QCPCurve*> m_coasts;
    QCPCurve* m_hyperbola = nullptr;
    QList<QCPCurve*> m_arcs;
    QCPCurve* m_coastPath = nullptr;
    QRectF m_box;                  // the region that must stay visible, display units
    QCPRange m_lastX, m_lastY;     // ranges as last set by keepEqualAspect
    QCPRange m_savedX, m_savedY, m_savedLastX, m_savedLastY; // the screen's, kept across an export
    UnitSystem m_builtUnits = UnitSystem::SI;
    bool m_compactLegend = false;
    bool m_reframe = true;         // next rebuild frames every curve
    bool m_userView = false;       // the user panned or zoomed: keep their view
};

} // namespace perigee::widgets

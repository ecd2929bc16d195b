#include "perigee/model/workbenchmodel.h"

#include "perigee/base/error.h"
#include "perigee/base/units.h"
#include "perigee/model/reasontext.h"
#include "perigee/model/targettext.h"

#include <algorithm>
#include <cmath>

namespace perigee::model {

namespace {

QString number(double value, int precision = 4)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    if (value == 0.0)
        value = 0.0; // -0 reads as 0
    if (std::fabs(value) >= 1000.0 && std::fabs(value) < 1.0e9)
        return QString::number(value, 'f', 0);
    return QString::number(value, 'g', precision);
}

QString shown(UnitSystem units, Quantity q, double si, int precision = 4)
{
    return number(toDisplay(units, q, si), precision) + QLatin1Char(' ') + QString::fromLatin1(unitName(units, q));
}

// λ as shown: a solved λ within 1e-9 R of zero is the time-open schedule itself (the root
// finder's resolution, far below the λ control's step), shown as 0 rather than as noise.
QString lambdaText(const WorkbenchSettings& s, double lambda)
{
    if (std::fabs(lambda) < 1e-9 * s.parkingRadius())
        lambda = 0.0;
    return shown(s.units, Quantity::Lambda, lambda);
}

double modeLambda(const WorkbenchSettings& s)
{
    return s.mode == ScheduleMode::FixedLambda ? s.lambda : 0.0;
}

// The target as the user stated it: "V∞ = 5000 ft/s", "C3 = -1.671 km²/s²", "apogee 384400 km".
QString targetText(const WorkbenchSettings& s)
{
    return targetDescription(s.problem(), s.target(), s.targetKind, s.units);
}

// The C3 range a family reaches, in the target's own terms.
QString reachText(const WorkbenchSettings& s, double minC3, double maxC3)
{
    const EscapeProblem p = s.problem();
    return QStringLiteral("%1 to %2").arg(targetValueText(p, Target::fromC3(minC3), s.targetKind, s.units),
                                          targetValueText(p, Target::fromC3(maxC3), s.targetKind, s.units));
}

// " with λ = -5000 ft" in fixed-lambda mode, nothing otherwise.
QString lambdaClause(const WorkbenchSettings& s)
{
    return s.mode == ScheduleMode::FixedLambda
        ? QStringLiteral(" with \u03BB = %1").arg(lambdaText(s, s.lambda))
        : QString();
}

// Why no N has a schedule, from the family ranges (which do not depend on the target).
QString noBurnsReason(const WorkbenchSettings& s, const std::vector<FamilyRange>& ranges)
{
    const bool bound = s.target().isBound();
    double lowest = HUGE_VAL;
    double highest = -HUGE_VAL;
    bool any = false;
    for (const auto& r : ranges) {
        if (!(bound ? r.reachesBound : r.exists))
            continue;
        any = true;
        lowest = std::min(lowest, r.minC3);
        highest = std::max(highest, r.maxC3);
    }
    const QString lam = lambdaClause(s);
    const int maxN = WorkbenchModel::maxOfferedBurns;
    const double c3 = s.target().c3();
    const EscapeProblem p = s.problem();
    if (!any)
        return QStringLiteral("no N from 1 to %1 reaches %2%3: no first impulse ends in exactly N burns (3.2-19)")
            .arg(maxN).arg(bound ? QStringLiteral("a bound target") : QStringLiteral("an escape")).arg(lam);
    if (c3 > highest)
        return QStringLiteral("%1 is more than any N up to %2 reaches%3 (at most %4)")
            .arg(targetText(s)).arg(maxN).arg(lam, targetValueText(p, Target::fromC3(highest), s.targetKind, s.units));
    if (c3 < lowest)
        return QStringLiteral("%1 is less than any N up to %2 reaches%3 (at least %4)")
            .arg(targetText(s)).arg(maxN).arg(lam, targetValueText(p, Target::fromC3(lowest), s.targetKind, s.units));
    return QStringLiteral("%1 falls between the ranges the N-burn families reach%2").arg(targetText(s), lam);
}

// Which constraint an infeasible schedule breaks, and by how much.
QString infeasibleReason(const Schedule& schedule)
{
    QStringList why;
    if (!schedule.shortBurnOk) {
        int over = 0;
        int which = 0;
        for (const auto& b : schedule.burns)
            if (b.burnTime >= schedule.maxBurnTime) {
                ++over;
                which = b.index;
            }
        const double excess = schedule.longestBurnTime - schedule.maxBurnTime;
        const QString by = QStringLiteral("%1 s (%2 %)").arg(number(excess), number(100.0 * excess / schedule.maxBurnTime, 3));
        if (over == 1)
            why << QStringLiteral("burn %1 lasts %2 s, %3 over the short-burn limit Tb_max = %4 s")
                       .arg(which).arg(number(schedule.longestBurnTime), by, number(schedule.maxBurnTime));
        else
            why << QStringLiteral("%1 of the %2 burns last longer than the short-burn limit Tb_max = %3 s; "
                                  "the longest, %4 s, is %5 over")
                       .arg(over).arg(schedule.burnCount()).arg(number(schedule.maxBurnTime), number(schedule.longestBurnTime), by);
    }
    if (!schedule.escapeConstraintOk)
        why << QStringLiteral("the orbit already escapes before burn %1, so fewer burns are needed")
                   .arg(schedule.burnCount());
    return why.join(QStringLiteral("; "));
}

} // namespace

WorkbenchModel::WorkbenchModel(QObject* parent) : QObject(parent), m_settings(io::appendixBSettings())
{
    m_backgroundTimer.setSingleShot(true);
    m_backgroundTimer.setInterval(120);
    connect(&m_backgroundTimer, &QTimer::timeout, this, &WorkbenchModel::startBackground);
    m_job.onProgress([this](int done, int total, const QString& what) { emit backgroundProgress(done, total, what); });
    m_job.onResult([this](Background bg) { onBackgroundResult(std::move(bg)); });
    // A job that stopped without a result (none is added once cancelled) leaves nothing busy.
    m_job.onFinished([this] { emit busyChanged(busy()); });
    recompute();
}

WorkbenchModel::~WorkbenchModel()
{
    cancelBackground();
}

void WorkbenchModel::setSettings(const WorkbenchSettings& settings)
{
    if (settings == m_settings)
        return;
    WorkbenchSettings sameDeparture = settings;
    sameDeparture.departure = m_settings.departure;
    const bool departureOnly = sameDeparture == m_settings;
    m_settings = settings;
    // The departure is aimed by its own panel: no schedule, family or design depends on it.
    if (departureOnly)
        m_results.settings = m_settings;
    emit settingsChanged();
    if (!departureOnly)
        recompute();
}

void WorkbenchModel::recompute()
{
    cancelBackground();
    ++m_generation;
    WorkbenchResults r;
    r.generation = m_generation;
    r.settings = m_settings;
    r.problem = m_settings.problem();
    try {
        io::validate(m_settings);
        r.inputsValid = true;
    } catch (const Error& e) {
        r.inputError = QString::fromStdString(e.what());
        r.inputErrorMessage = e.message();
    }

    if (r.inputsValid) {
        try {
            solveSynchronous(r);
        } catch (const Error& e) {
            // A precondition the validation did not anticipate: show it, never crash.
            r.inputsValid = false;
            r.inputError = QString::fromStdString(e.what());
            r.inputErrorMessage = e.message();
            r.scheduleOk = false;
        }
    }

    if (m_families && m_familiesProblem == r.problem)
        r.families = m_families;
    m_results = std::move(r);
    if (m_results.scheduleOk)
        m_lastValid = m_results;
    else if (m_lastValid && m_lastValid->problem != m_results.problem)
        m_lastValid.reset(); // never dim one problem's schedule beside another's plots
    emit resultsChanged();

    if (m_results.inputsValid && m_backgroundEnabled) {
        m_backgroundTimer.start();
        emit busyChanged(true);
    } else {
        emit busyChanged(false);
    }
}

void WorkbenchModel::solveSynchronous(WorkbenchResults& r)
{
    const double lambda = modeLambda(m_settings);
    const Target target = m_settings.target();
    r.ranges = familyRanges(r.problem, lambda);
    for (const auto& fr : r.ranges)
        if (reachesTarget(fr, target))
            r.availableBurns.push_back(fr.burns);
    if (r.availableBurns.empty())
        r.burnsReason = noBurnsReason(m_settings, r.ranges);

    if (m_settings.mode == ScheduleMode::FixedTransferTime)
        r.schedule = solveForTransferTime(r.problem, target, m_settings.burns, m_settings.transferTime);
    else
        r.schedule = solveForTarget(r.problem, target, m_settings.burns, lambda);
    r.scheduleOk = r.schedule.ok() && r.schedule.schedule.has_value();
    if (r.schedule.schedule)
        r.solvedLambda = r.schedule.schedule->lambda;

    // N = 1 has no coast, so no transfer time to trade.
    for (const auto& fr : familyRanges(r.problem, 0.0))
        if (fr.burns > 1 && reachesTarget(fr, target))
            r.targetBurns.push_back(fr.burns);
    traceCoarseTradeoff(r);

    // Fixed-lambda mode: the lambda at which this N reaches the target, the lambda slider's
    // span. It does not depend on lambda, so a lambda drag reuses it.
    if (m_settings.mode == ScheduleMode::FixedLambda) {
        if (!m_lambdaDomain || m_lambdaDomainProblem != r.problem || m_lambdaDomainC3 != target.c3()
            || m_lambdaDomain->burns != m_settings.burns) {
            m_lambdaDomain = lambdaDomain(r.problem, target, m_settings.burns);
            m_lambdaDomainProblem = r.problem;
            m_lambdaDomainC3 = target.c3();
        }
        r.lambdaDomain = m_lambdaDomain;
    }

    // The best N over every offered N, as perigee-cli best asks it: an N whose time-open schedule
    // misses the target can still meet T_s at another lambda.
    if (m_settings.mode == ScheduleMode::FixedTransferTime) {
        r.best = bestForTransferTime(r.problem, target, m_settings.transferTime, limits::minBurns, maxOfferedBurns);
        for (const auto& c : r.best->candidates)
            if (c.status == Status::Ok)
                r.transferTimeBurns.push_back(c.burns);
    }
}

const std::vector<FamilyRange>& WorkbenchModel::familyRanges(const EscapeProblem& problem, double lambda)
{
    // The mode's lambda and the time-open one, each kept while its problem and lambda hold.
    RangesCache& cache = lambda == 0.0 ? m_openRanges : m_modeRanges;
    if (cache.ranges.empty() || cache.problem != problem || cache.lambda != lambda) {
        cache.ranges.clear();
        for (int n = 1; n <= maxOfferedBurns; ++n)
            cache.ranges.push_back(familyRange(problem, n, lambda));
        cache.problem = problem;
        cache.lambda = lambda;
    }
    return cache.ranges;
}

void WorkbenchModel::traceCoarseTradeoff(WorkbenchResults& r) const
{
    // Every N of the settings' range that has a coast, widened to hold the current N: core
    // draws each N whose family reaches the target at some lambda, with lambda = 0 on its curve
    // or not, and says why the others have none.
    int lo = std::max(2, m_settings.tradeoffMinBurns);
    int hi = std::max(lo, std::min(m_settings.tradeoffMaxBurns, maxOfferedBurns));
    if (m_settings.burns >= 2) {
        lo = std::min(lo, m_settings.burns);
        hi = std::max(hi, m_settings.burns);
    }
    r.tradeoffMinBurns = lo;
    r.tradeoffMaxBurns = hi;
    // Synchronously only the coarse curves nearest the current N (a curve costs about the same
    // however few points it has); the background job traces them all.
    const int centre = std::clamp(m_settings.burns, lo, hi);
    const int coarseLo = std::max(lo, std::min(centre - coarseTradeoffCurves / 2, hi - coarseTradeoffCurves + 1));
    const int coarseHi = std::min(hi, coarseLo + coarseTradeoffCurves - 1);
    r.tradeoff = traceTradeoff(r.problem, m_settings.target(), coarseLo, coarseHi,
                               std::min(coarseTradeoffPoints, m_settings.tradeoffPoints));
}

void WorkbenchModel::cancelBackground()
{
    m_backgroundTimer.stop();
    m_job.cancel();
}

void WorkbenchModel::startBackground()
{
    if (!m_results.inputsValid)
        return;
    const EscapeProblem problem = m_results.problem;
    const WorkbenchSettings settings = m_settings;
    std::optional<Schedule> schedule;
    if (m_results.scheduleOk)
        schedule = m_results.schedule.schedule;
    const int lo = m_results.tradeoffMinBurns;
    const int hi = m_results.tradeoffMaxBurns;
    const bool needFamilies = !m_families || m_familiesProblem != problem;

    auto job = [problem, settings, schedule, lo, hi, needFamilies](QPromise<Background>& promise) {
        const SteeringLaw laws[] = {SteeringLaw::Primer, SteeringLaw::Tangent, SteeringLaw::Inertial};
        const int total = 1 + (schedule ? 3 : 0) + (needFamilies ? 1 : 0);
        promise.setProgressRange(0, total);
        Background out;
        int done = 0;
        if (lo > 0 && hi >= lo) {
            promise.setProgressValueAndText(done, QStringLiteral("tradeoff family, %1 points per curve").arg(settings.tradeoffPoints));
            out.tradeoff = traceTradeoff(problem, settings.target(), lo, hi, settings.tradeoffPoints);
        }
        promise.setProgressValue(++done);
        if (schedule) {
            for (SteeringLaw law : laws) {
                if (promise.isCanceled())
                    return;
                promise.setProgressValueAndText(done, QStringLiteral("integrating the %1 burns").arg(QString::fromLatin1(steeringLawName(law))));
                PropagationOptions options;
                options.steering = law;
                TrajectoryObserver observer;
                if (law == settings.steering)
                    observer = [&out](const TrajectorySample& sample) { out.trajectory.push_back(sample); };
                out.verification.push_back(verifySchedule(problem, *schedule, settings.target(), options, observer));
                promise.setProgressValue(++done);
            }
        }
        if (needFamilies && !promise.isCanceled()) {
            promise.setProgressValueAndText(done, QStringLiteral("scanning the N-burn families"));
            try {
                FamiliesRequest request;
                request.vinfs = thesisFamilyVinfs();
                auto data = std::make_shared<FamiliesData>(
                    computeFamiliesData(problem, request, [&promise] { return promise.isCanceled(); }));
                if (!data->cancelled)
                    out.families = std::move(data);
            } catch (const Error&) {
                // An invalid problem for the scan: the families plot stays dimmed.
            }
            promise.setProgressValue(++done);
        }
        if (!promise.isCanceled())
            promise.addResult(std::move(out));
    };

    m_job.run(job);
}

void WorkbenchModel::onBackgroundResult(Background bg)
{
    if (!bg.tradeoff.curves.empty()) {
        m_results.tradeoff = std::move(bg.tradeoff);
        m_results.tradeoffFine = true;
    }
    m_results.verification = std::move(bg.verification);
    m_results.trajectory = std::move(bg.trajectory);
    m_results.verificationDone = true;
    if (bg.families) {
        m_families = bg.families;
        m_familiesProblem = m_results.problem;
    }
    if (m_families && m_familiesProblem == m_results.problem)
        m_results.families = m_families;
    if (m_results.scheduleOk)
        m_lastValid = m_results;
    emit backgroundResultsChanged();
}

void WorkbenchModel::setBackgroundEnabled(bool enabled)
{
    m_backgroundEnabled = enabled;
    if (!enabled) {
        cancelBackground();
        emit busyChanged(false);
    }
}

bool WorkbenchModel::waitForBackground(int timeoutMs)
{
    if (!m_backgroundEnabled)
        return true;
    if (m_backgroundTimer.isActive()) {
        m_backgroundTimer.stop();
        startBackground();
    }
    return m_job.waitForFinished(timeoutMs);
}

QString WorkbenchModel::problemText() const
{
    const WorkbenchResults& r = m_results;
    const WorkbenchSettings& s = m_settings;
    if (!r.inputsValid)
        return reasonText(r.inputErrorMessage, s.units);
    if (r.scheduleOk)
        return {};
    const int n = s.burns;
    if (r.schedule.status == Status::Infeasible && r.schedule.schedule) {
        const QString why = infeasibleReason(*r.schedule.schedule);
        return QStringLiteral("The %1-burn schedule is not feasible: %2.").arg(n).arg(why.isEmpty() ? reasonText(r.schedule.reason, s.units) : why);
    }
    QString text;
    const FamilyRange* range = n >= 1 && n <= static_cast<int>(r.ranges.size()) ? &r.ranges[static_cast<std::size_t>(n - 1)] : nullptr;
    if (s.mode == ScheduleMode::FixedTransferTime) {
        text = QStringLiteral("No %1-burn schedule reaches %2 in T_s = %3 h")
                   .arg(n).arg(targetText(s), number(toDisplay(s.units, Quantity::Hours, s.transferTime)));
        if (!r.transferTimeBurns.empty())
            text += QStringLiteral(": N = %1 to %2 do (with every burn short)").arg(r.transferTimeBurns.front()).arg(r.transferTimeBurns.back());
        return text + QLatin1Char('.');
    }
    if (range && !(s.target().isBound() ? range->reachesBound : range->exists))
        text = QStringLiteral("No %1-burn schedule%2: no first impulse ends in exactly %1 burns").arg(n).arg(lambdaClause(s));
    else if (range)
        text = QStringLiteral("No %1-burn schedule reaches %2%3: the %1-burn family reaches %4")
                   .arg(n).arg(targetText(s), lambdaClause(s), reachText(s, range->minC3, range->maxC3));
    else
        text = QStringLiteral("No %1-burn schedule reaches %2%3").arg(n).arg(targetText(s), lambdaClause(s));
    if (!r.burnsReason.isEmpty())
        text += QStringLiteral("; %1").arg(r.burnsReason);
    else if (std::find(r.availableBurns.begin(), r.availableBurns.end(), n) == r.availableBurns.end())
        text += QStringLiteral("; N = %1 to %2 do").arg(r.availableBurns.front()).arg(r.availableBurns.back());
    return text + QLatin1Char('.');
}

QString WorkbenchModel::headline() const
{
    const WorkbenchResults& r = m_results;
    QString text;
    if (r.scheduleOk && r.schedule.schedule) {
        const Schedule& s = *r.schedule.schedule;
        const UnitSystem u = m_settings.units;
        text = QStringLiteral("N = %1: gravity loss %2 of %3 impulse, transfer time %4 h, longest burn %5 s of Tb_max %6 s")
                   .arg(s.burnCount())
                   .arg(shown(u, Quantity::Speed, s.gravityLoss), shown(u, Quantity::Speed, s.totalImpulse),
                        number(toDisplay(u, Quantity::Hours, s.transferTime)), number(s.longestBurnTime),
                        number(s.maxBurnTime));
        if (m_settings.mode == ScheduleMode::FixedTransferTime)
            text += QStringLiteral(", solved \u03BB = %1").arg(lambdaText(m_settings, s.lambda));
    } else {
        text = QStringLiteral("No valid schedule: plots show the last valid inputs, dimmed.");
    }
    if (r.settings.mode == ScheduleMode::FixedTransferTime && r.best && r.best->ok()) {
        const UnitSystem u = r.settings.units;
        text += QStringLiteral(" | best N for T_s = %1 h: N = %2 (gravity loss %3 %4)")
                    .arg(QString::number(toDisplay(u, Quantity::Hours, r.settings.transferTime), 'g', 4))
                    .arg(r.best->burns)
                    .arg(QString::number(toDisplay(u, Quantity::Speed, r.best->best.schedule->gravityLoss), 'f', 2),
                         QString::fromLatin1(unitName(u, Quantity::Speed)));
    }
    return text;
}

std::optional<int> WorkbenchModel::betterBurns() const
{
    const WorkbenchResults& r = m_results;
    if (r.settings.mode != ScheduleMode::FixedTransferTime || !r.best || !r.best->ok() || r.best->burns == r.settings.burns)
        return std::nullopt;
    return r.best->burns;
}

} // namespace perigee::model

#include "perigee/singleton/optimum.h"

#include "perigee/base/constants.h"
#include "perigee/base/error.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

#include <algorithm>
#include <cmath>

// Notation (Singleton 3.2): x_i is the total impulse after burn i (the thesis's Delta-V_i),
// x_0 = 0, x_N = Delta-V_I; burn k runs from x_{k-1} to x_k with impulse d_k = x_k - x_{k-1}.
// With Theta(x) = (m0 c/F)(1 - e^{-x/c}), the total burn time to impulse x (3.2-4), the exact
// burn time (3.1-6) is Tb_k = Theta(x_k) - Theta(x_{k-1}), and Theta'(x) = m(x)/F (3.2-10).
//
// Cost (3.2-6) over C_inf (constant: C_inf depends on V_inf only, fixed by x_N):
//     Psi(x) = sum_k h(d_k) Tb_k^2,       h(d) = d f(d)   (f = 1 for the thesis's (3.2-13)).
// x_i (1 <= i <= N-1) ends burn i and starts burn i+1, so
//     dPsi/dx_i = h'(d_i) Tb_i^2 + 2 h(d_i) Tb_i m_i/F - h'(d_{i+1}) Tb_{i+1}^2 - 2 h(d_{i+1}) Tb_{i+1} m_i/F.
// With f = 1 (h = d, h' = 1) this is (3.2-9)/(3.2-12) of the thesis.
// Time term: J = C_inf [Psi + lambda (T_s - T_sd)], T_s = sum_{i=1}^{N-1} T(x_i) (3.2-7), so the
// first-order condition for x_i is
//     F_i = dPsi/dx_i + lambda T'(x_i) = 0,                                   (3.2-13)
// and (3.2-14) closes the system: G = x_N - Delta-V_I = 0 (Appendix C.5, C.5-1).
//
// Sign of lambda. Replacing the exact burn times by (3.2-16), Tb_i = (m_{i-1}/F) d_i and
// Tb_{i+1} = (m_i/F) d_{i+1}, F_i = 0 becomes
//     d_{i+1}^2 = (1/3)[r^2 + 2r] d_i^2 + (lambda/3)(F/m_i)^2 T'(x_i),   r = m_{i-1}/m_i,
// which is recursionRadicand() of model.cpp exactly. So lambda here is nu_1/C_inf of (3.2-3),
// the sign of (3.2-17/18). Eq. (4.2-2) prints lambda = -nu_1/C_inf; with that sign the
// recursion would carry -lambda/3, and Figure 4.8 (lambda = 20000 ft gives the *shorter*
// T_s, as a positive multiplier on T_s - T_sd must) would not come out. We keep (3.2-18).
//
// The exact condition differs from the recursion only through Tb's series
// Tb = (m/F) d (1 - u/2 + u^2/6 - ...), u = d/c, and f = 1 - u^2/60: at lambda = 0 the exact
// impulse ratio obeys rho^2 = 1 + 4u/3 + 4u^2/3 + O(u^3) against the recursion's
// (e^{2u} + 2e^u)/3 = 1 + 4u/3 + u^2 + O(u^3), a relative difference u^2/6 in each ratio
// d_{i+1}/d_i; f changes the ratio only at O(u^3/13). (tests/optimum use this estimate.)
namespace perigee {

namespace {

constexpr double kResidualTolerance = 1e-10; // dimensionless, see ExactSolution

// h(d) = d f(d) with f of (2.1-3): h = 6c coth(u/2) - 12c/u, u = d/c, and its derivatives
// in d. Below u = 0.1 the series from coth's Laurent expansion, f = sum a_n u^{2n} with
// a = 1, -1/60, 1/2520, -1/100800, 1/3991680 (next term 6.3e-9 u^10), avoids the
// cancellation of the closed forms (~12/u^2 eps in h', ~240/u^4 eps in h'').
struct MomentTerm {
    double h = 0.0;  // m/s
    double h1 = 0.0; // dh/dd, -
    double h2 = 0.0; // d2h/dd2, s/m
};

MomentTerm momentTerm(double impulse, double c, bool exactCorrection)
{
    if (!exactCorrection)
        return {impulse, 1.0, 0.0};
    const double u = impulse / c;
    MomentTerm t;
    if (std::abs(u) < 0.1) {
        static constexpr double a[] = {1.0, -1.0 / 60.0, 1.0 / 2520.0, -1.0 / 100800.0, 1.0 / 3991680.0};
        const double u2 = u * u;
        double f = 0.0, h1 = 0.0, h2 = 0.0, p = 1.0; // p = u^{2n}
        for (int n = 0; n < 5; ++n) {
            f += a[n] * p;
            h1 += (2 * n + 1) * a[n] * p;
            if (n > 0)
                h2 += 2 * n * (2 * n + 1) * a[n] * p / u;
            p *= u2;
        }
        t.h = impulse * f;
        t.h1 = h1;
        t.h2 = h2 / c;
        return t;
    }
    const double coth = 1.0 / std::tanh(0.5 * u);
    const double csch2 = coth * coth - 1.0;
    t.h = 6.0 * c * coth - 12.0 * c / u;
    t.h1 = -3.0 * csch2 + 12.0 / (u * u);
    t.h2 = (3.0 * csch2 * coth - 24.0 / (u * u * u)) / c;
    return t;
}

// Second derivative of the coast period (3.2-7) in x: with q = R/(2 mu - R v^2), v = V0 + x,
// T' = 6 pi mu v q^{5/2} (3.2-20) and dq/dv = 2 v q^2, so T'' = 6 pi mu (q^{5/2} + 5 v^2 q^{7/2}).
double coastPeriodSecondDerivative(const EscapeProblem& problem, double totalImpulse)
{
    const double v = problem.parkingPerigeeSpeed() + totalImpulse;
    const double r = problem.parkingRadius;
    const double q = r / (2.0 * problem.gravitationalParameter - r * v * v);
    const double q52 = q * q * std::sqrt(q);
    return 6.0 * constants::pi * problem.gravitationalParameter * (q52 + 5.0 * v * v * q52 * q);
}

// Psi's gradient and tridiagonal Hessian at x = (x_0 .. x_N), plus, per index, the sum of the
// magnitudes of the gradient's terms (the scale that the residual is measured against).
struct CostDerivatives {
    Eigen::VectorXd gradient;    // dPsi/dx_i, i = 0..N, s^2 per (m/s)
    Eigen::VectorXd hessianDiag; // d2Psi/dx_i^2
    Eigen::VectorXd hessianOff;  // d2Psi/dx_i dx_{i+1}, i = 0..N-1
    Eigen::VectorXd termScale;
};

CostDerivatives costDerivatives(const EscapeProblem& problem, const Eigen::VectorXd& x, bool exactCorrection)
{
    const int n = static_cast<int>(x.size()) - 1;
    const double c = problem.exhaustVelocity();
    const double massOverThrust0 = 1.0 / problem.initialAcceleration(); // m0/F, s^2/m
    CostDerivatives out;
    out.gradient = Eigen::VectorXd::Zero(n + 1);
    out.hessianDiag = Eigen::VectorXd::Zero(n + 1);
    out.hessianOff = Eigen::VectorXd::Zero(n);
    out.termScale = Eigen::VectorXd::Zero(n + 1);
    for (int k = 1; k <= n; ++k) {
        const double a = x[k - 1];
        const double b = x[k];
        const double d = b - a;
        const MomentTerm m = momentTerm(d, c, exactCorrection);
        const double tb = burnDuration(problem, a, d);             // (3.1-6)
        const double dThetaA = massOverThrust0 * std::exp(-a / c); // m_{k-1}/F (3.2-10)
        const double dThetaB = massOverThrust0 * std::exp(-b / c); // m_k/F
        const double ddThetaA = -dThetaA / c;
        const double ddThetaB = -dThetaB / c;
        const double t2 = tb * tb;
        out.gradient[k] += m.h1 * t2 + 2.0 * m.h * tb * dThetaB;
        out.gradient[k - 1] += -m.h1 * t2 - 2.0 * m.h * tb * dThetaA;
        out.termScale[k] += std::abs(m.h1) * t2 + 2.0 * std::abs(m.h) * tb * dThetaB;
        out.termScale[k - 1] += std::abs(m.h1) * t2 + 2.0 * std::abs(m.h) * tb * dThetaA;
        out.hessianDiag[k] += m.h2 * t2 + 4.0 * m.h1 * tb * dThetaB + 2.0 * m.h * dThetaB * dThetaB + 2.0 * m.h * tb * ddThetaB;
        out.hessianDiag[k - 1] += m.h2 * t2 + 4.0 * m.h1 * tb * dThetaA + 2.0 * m.h * dThetaA * dThetaA - 2.0 * m.h * tb * ddThetaA;
        out.hessianOff[k - 1] += -m.h2 * t2 - 2.0 * m.h1 * tb * (dThetaA + dThetaB) - 2.0 * m.h * dThetaA * dThetaB;
    }
    return out;
}

// One square system for Powell's hybrid method: either (C.5-1) with fixed lambda (mode
// FirstOrder) or the KKT system of the true optimum (mode TrueOptimum, with lambda as an extra
// unknown when T_s is constrained). In both, G = x_N - Delta-V_I of (C.5-1) is linear with the
// row (0 .. 0 1) of (C.5-7): Newton satisfies it exactly in its first step and keeps it, so it is
// eliminated (x_N = Delta-V_I) and the unknowns are x_1..x_{N-1}. Keeping it as an equation lets a
// trust-region method trade G against the F_i where (3.2-13) has no root, and hides that.
// Unknowns are scaled: x_j = y_j Delta-V_I, lambda = z lambdaScale; equations are divided by
// tau^2 (tau = a typical burn time), the T_s constraint made relative.
struct System {
    enum class Mode { FirstOrder, TrueOptimum };
    const EscapeProblem* problem = nullptr;
    Mode mode = Mode::FirstOrder;
    int burns = 0;
    double totalImpulse = 0.0;    // Delta-V_I, m/s
    double lambda = 0.0;          // fixed multiplier (FirstOrder, or TrueOptimum without T_s)
    std::optional<double> transferTime;
    double lambdaScale = 1.0;     // m
    double tau2 = 1.0;            // s^2
    double gap = 0.0;             // VE - V0, m/s

    int unknowns() const { return burns - 1 + (constrainedTime() ? 1 : 0); }
    bool constrainedTime() const { return mode == Mode::TrueOptimum && transferTime.has_value(); }
    bool exactCorrection() const { return mode == Mode::TrueOptimum; }

    Eigen::VectorXd totals(const Eigen::VectorXd& y) const
    {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(std::max(burns, 1) + 1);
        for (int j = 1; j < burns; ++j)
            x[j] = y[j - 1] * totalImpulse;
        x[burns] = totalImpulse; // (3.2-14)
        return x;
    }
    double multiplier(const Eigen::VectorXd& y) const { return constrainedTime() ? y[burns - 1] * lambdaScale : lambda; }

    // Impulses positive, and every coast elliptic where T or T' is needed.
    bool admissible(const Eigen::VectorXd& x, double lam) const
    {
        for (int k = 1; k <= burns; ++k)
            if (!(x[k] > x[k - 1]))
                return false;
        const bool needsPeriods = lam != 0.0 || constrainedTime();
        return !needsPeriods || burns < 2 || x[burns - 1] < gap;
    }

    void residual(const Eigen::VectorXd& y, Eigen::VectorXd& f, Eigen::VectorXd* scale = nullptr) const
    {
        const Eigen::VectorXd x = totals(y);
        const double lam = multiplier(y);
        f.resize(unknowns());
        if (scale)
            scale->resize(unknowns());
        if (!admissible(x, lam)) {
            // A barrier for the trust region: any step here is rejected and the radius shrinks.
            f.setConstant(1e3);
            if (scale)
                scale->setOnes();
            return;
        }
        const CostDerivatives cd = costDerivatives(*problem, x, exactCorrection());
        for (int i = 1; i < burns; ++i) {
            const double timeTerm = lam != 0.0 ? lam * coastPeriodDerivative(*problem, x[i]) : 0.0;
            f[i - 1] = (cd.gradient[i] + timeTerm) / tau2; // (3.2-13)
            if (scale)
                (*scale)[i - 1] = (cd.termScale[i] + std::abs(timeTerm)) / tau2;
        }
        if (constrainedTime()) {
            double ts = 0.0;
            for (int i = 1; i < burns; ++i)
                ts += coastPeriod(*problem, x[i]); // (3.2-7)
            f[burns - 1] = (ts - *transferTime) / *transferTime;
            if (scale)
                (*scale)[burns - 1] = 1.0;
        }
    }

    void jacobian(const Eigen::VectorXd& y, Eigen::MatrixXd& jac) const
    {
        const int m = unknowns();
        jac = Eigen::MatrixXd::Zero(m, m);
        const Eigen::VectorXd x = totals(y);
        const double lam = multiplier(y);
        if (!admissible(x, lam))
            return;
        const CostDerivatives cd = costDerivatives(*problem, x, exactCorrection());
        const double sx = totalImpulse / tau2;
        const int xUnknowns = burns - 1;
        for (int i = 1; i < burns; ++i) {
            const int row = i - 1;
            double diag = cd.hessianDiag[i];
            if (lam != 0.0)
                diag += lam * coastPeriodSecondDerivative(*problem, x[i]);
            jac(row, i - 1) = sx * diag;
            if (i >= 2)
                jac(row, i - 2) = sx * cd.hessianOff[i - 1];
            if (i <= xUnknowns - 1)
                jac(row, i) = sx * cd.hessianOff[i];
            if (constrainedTime())
                jac(row, burns - 1) = lambdaScale * coastPeriodDerivative(*problem, x[i]) / tau2;
        }
        if (constrainedTime()) {
            for (int j = 1; j < burns; ++j)
                jac(burns - 1, j - 1) = totalImpulse * coastPeriodDerivative(*problem, x[j]) / *transferTime;
        }
    }
};

struct HybridFunctor {
    const System* system;
    int inputs() const { return system->unknowns(); }
    int values() const { return system->unknowns(); }
    int operator()(const Eigen::VectorXd& y, Eigen::VectorXd& f) const
    {
        system->residual(y, f);
        return 0;
    }
    int df(const Eigen::VectorXd& y, Eigen::MatrixXd& jac) const
    {
        system->jacobian(y, jac);
        return 0;
    }
};

struct SolveOutcome {
    Eigen::VectorXd y;
    double stationarity = 0.0;
    double constraint = 0.0;
    int iterations = 0;
    Reason solverNote;
    double stallMeasure = 1e300; // sigma_min(J) |y| / |F| at the end: < 1 when no root is near
};

// Relative residuals: each stationarity equation against the magnitude of its terms.
void measure(const System& sys, const Eigen::VectorXd& y, double& stationarity, double& constraint)
{
    Eigen::VectorXd f, scale;
    sys.residual(y, f, &scale);
    stationarity = 0.0;
    for (int i = 0; i < sys.burns - 1; ++i)
        stationarity = std::max(stationarity, std::abs(f[i]) / std::max(scale[i], 1e-300));
    constraint = 0.0;
    if (sys.constrainedTime())
        constraint = std::abs(f[sys.burns - 1]);
    const Eigen::VectorXd x = sys.totals(y);
    constraint = std::max(constraint, std::abs(x[sys.burns] - sys.totalImpulse) / sys.totalImpulse);
}

const char* hybridStatusText(Eigen::HybridNonLinearSolverSpace::Status s)
{
    using namespace Eigen::HybridNonLinearSolverSpace;
    switch (s) {
    case RelativeErrorTooSmall: return "step below tolerance";
    case TolTooSmall: return "no further improvement possible at machine precision";
    case TooManyFunctionEvaluation: return "too many function evaluations";
    case NotMakingProgressJacobian: return "not making progress (Jacobian)";
    case NotMakingProgressIterations: return "not making progress (iterations)";
    case ImproperInputParameters: return "improper input";
    case UserAsked: return "stopped";
    default: return "running";
    }
}

void polish(const System& sys, Eigen::VectorXd& y, SolveOutcome& out);

SolveOutcome solveSystem(const System& sys, Eigen::VectorXd y)
{
    SolveOutcome out;
    if (y.size() == 0) { // N = 1: x_1 = Delta-V_I, nothing to solve
        out.y = y;
        out.solverNote = "one burn";
        measure(sys, y, out.stationarity, out.constraint);
        return out;
    }
    HybridFunctor functor{&sys};
    Eigen::HybridNonLinearSolver<HybridFunctor> solver(functor);
    solver.parameters.xtol = 1e-14;
    solver.parameters.maxfev = 200 * (y.size() + 1);
    solver.parameters.factor = 1.0; // the start (the recursion) is close: a modest first trust radius
    const auto status = solver.solve(y);
    out.iterations = static_cast<int>(solver.njev);
    out.solverNote = hybridStatusText(status);

    polish(sys, y, out);
    measure(sys, y, out.stationarity, out.constraint);
    if (std::max(out.stationarity, out.constraint) > kResidualTolerance) {
        // No root found: minimise |F|^2 instead (Levenberg-Marquardt, MINPACK lmder). It either
        // finds the root the hybrid method missed or stops where J^T F = 0 with F != 0.
        Eigen::LevenbergMarquardt<HybridFunctor> lm(functor);
        lm.parameters.ftol = 1e-15;
        lm.parameters.xtol = 1e-15;
        lm.parameters.gtol = 1e-12;
        lm.parameters.maxfev = 400 * (y.size() + 1);
        const auto lmStatus = lm.minimize(y);
        out.iterations += static_cast<int>(lm.njev);
        out.solverNote += ", then Levenberg-Marquardt: status " + Reason(count(static_cast<int>(lmStatus)));
        polish(sys, y, out);
    }
    out.y = y;
    measure(sys, y, out.stationarity, out.constraint);
    // At a nonzero minimum of |F|^2 its gradient 2 J^T F vanishes with F != 0: J is singular.
    // sigma_min |y| / |F| < 1 says the linearised equations put any root farther away than
    // the unknowns' own size (Delta-V_I in impulse): no root nearby.
    Eigen::VectorXd f;
    Eigen::MatrixXd jac;
    sys.jacobian(y, jac);
    sys.residual(y, f);
    const Eigen::VectorXd sigma = jac.jacobiSvd().singularValues();
    out.stallMeasure = f.norm() > 0.0 ? sigma[sigma.size() - 1] * std::max(1.0, y.norm()) / f.norm() : 1e300;
    return out;
}

// Newton steps with the exact Jacobian (the hybrid method finishes on Broyden updates), each
// kept only if it lowers the residual norm.
void polish(const System& sys, Eigen::VectorXd& y, SolveOutcome& out)
{
    Eigen::VectorXd f;
    sys.residual(y, f);
    Eigen::MatrixXd jac;
    for (int pass = 0; pass < 4; ++pass) {
        sys.jacobian(y, jac);
        const Eigen::VectorXd step = jac.fullPivLu().solve(-f);
        if (!step.allFinite())
            break;
        Eigen::VectorXd trial = y + step;
        Eigen::VectorXd ft;
        sys.residual(trial, ft);
        if (!(ft.norm() < f.norm()))
            break;
        y = trial;
        f = ft;
        ++out.iterations;
    }
}

// Second-order test: Hessian of the Lagrangian (Psi + lambda T_s over the free x_1..x_{N-1})
// projected on the tangent space of the T_s constraint (when constrained).
bool secondOrder(const EscapeProblem& problem, const Eigen::VectorXd& x, double lam, bool exactCorrection, bool timeConstrained)
{
    const int n = static_cast<int>(x.size()) - 1;
    if (n < 2)
        return true;
    const CostDerivatives cd = costDerivatives(problem, x, exactCorrection);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n - 1, n - 1);
    for (int i = 1; i < n; ++i) {
        h(i - 1, i - 1) = cd.hessianDiag[i] + (lam != 0.0 ? lam * coastPeriodSecondDerivative(problem, x[i]) : 0.0);
        if (i + 1 < n)
            h(i - 1, i) = h(i, i - 1) = cd.hessianOff[i];
    }
    Eigen::MatrixXd z = Eigen::MatrixXd::Identity(n - 1, n - 1);
    if (timeConstrained) {
        if (n < 3)
            return true; // one free total, fixed by T_s: an isolated feasible point
        Eigen::RowVectorXd g(n - 1);
        for (int i = 1; i < n; ++i)
            g[i - 1] = coastPeriodDerivative(problem, x[i]);
        z = Eigen::FullPivLU<Eigen::MatrixXd>(g).kernel();
    }
    const Eigen::MatrixXd reduced = z.transpose() * h * z;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(reduced, Eigen::EigenvaluesOnly);
    return eig.eigenvalues().minCoeff() > 0.0;
}

void finish(const EscapeProblem& problem, const System& sys, const SolveOutcome& outcome, const Schedule& recursion, ExactSolution& sol)
{
    const Eigen::VectorXd x = sys.totals(outcome.y);
    sol.multiplier = sys.multiplier(outcome.y);
    sol.impulses.resize(sys.burns);
    for (int k = 1; k <= sys.burns; ++k)
        sol.impulses[k - 1] = x[k] - x[k - 1];
    sol.stationarityResidual = outcome.stationarity;
    sol.constraintResidual = outcome.constraint;
    sol.residualNorm = std::max(outcome.stationarity, outcome.constraint);
    sol.iterations = outcome.iterations;
    const bool positive = std::all_of(sol.impulses.begin(), sol.impulses.end(), [](double d) { return d > 0.0; });
    if (!positive || !std::isfinite(sol.residualNorm)) {
        sol.status = Status::NotConverged;
        sol.reason = "the iteration left the region of positive impulses (" + outcome.solverNote + ")";
        sol.impulses.clear();
        return;
    }
    sol.schedule = evaluateSchedule(problem, sol.impulses, sol.multiplier);
    sol.secondOrderOk = secondOrder(problem, x, sol.multiplier, sys.exactCorrection(), sys.constrainedTime());
    for (int k = 0; k < sys.burns && k < recursion.burnCount(); ++k)
        sol.maxImpulseDifference = std::max(sol.maxImpulseDifference, std::abs(sol.impulses[k] - recursion.burns[k].impulse));
    sol.gravityLossDifference = sol.schedule.gravityLoss - recursion.gravityLoss;

    if (!(sol.residualNorm <= kResidualTolerance) && outcome.stallMeasure < 1.0) {
        // Both solvers stall at a nonzero minimum of |F| (J^T F = 0, F != 0): the equations have
        // no root near the start; with this lambda the exact N-burn family folds before V_inf.
        sol.status = Status::NoSolution;
        sol.reason = "the equations have no root near the recursion's schedule: the residual has a nonzero minimum " +
                     Reason(ratio(sol.residualNorm, 4)) + " there (sigma_min |y|/|F| = " + ratio(outcome.stallMeasure, 4) +
                     "); with " + Symbol::Lambda + " = " + significant(sol.multiplier, Quantity::Lambda, 4) +
                     " the N-burn family folds before this " + Symbol::Vinf;
    } else if (!(sol.residualNorm <= kResidualTolerance)) {
        sol.status = Status::NotConverged;
        sol.reason = "residual " + Reason(ratio(sol.residualNorm, 4)) + " above tolerance " + ratio(kResidualTolerance, 4) + " (" +
                     outcome.solverNote + "; sigma_min |y|/|F| = " + ratio(outcome.stallMeasure, 4) + ")";
    } else if (!sol.schedule.escapeConstraintOk) {
        sol.status = Status::Infeasible;
        sol.reason = "burn " + Reason(count(sys.burns - 1)) + " already reaches escape speed (3.1-12)";
    } else if (!sol.schedule.shortBurnOk) {
        sol.status = Status::Infeasible;
        sol.reason = "a burn lasts " + Reason(significant(sol.schedule.longestBurnTime, Quantity::Time, 4)) + ", over Tb_max = " +
                     significant(sol.schedule.maxBurnTime, Quantity::Time, 4) + " (3.1-11)";
    } else if (!sol.schedule.massOk) {
        sol.status = Status::Infeasible;
        sol.reason = lastBurnMassReason(sol.schedule);
    } else if (sys.mode == System::Mode::TrueOptimum && !sol.secondOrderOk) {
        sol.status = Status::NotConverged;
        sol.reason = "stationary point is not a minimum (reduced Hessian not positive definite)";
    } else {
        sol.status = Status::Ok;
        sol.reason.clear();
    }
}

void requireInputs(const EscapeProblem& problem, const Target& target, int burns, std::optional<double> transferTime)
{
    problem.validate();
    validateTarget(problem, target);
    if (burns < limits::minBurns || burns > limits::maxBurns)
        throw Error("burns = " + Reason(count(burns)) + " is out of range: it must be >= " + count(limits::minBurns) + " and <= " +
                    count(limits::maxBurns));
    if (transferTime)
        requirePositive("transfer time", *transferTime, limits::maxOptimumTransferTime, Quantity::Time);
}

} // namespace

OptimumReport solveOptimumFrom(const EscapeProblem& problem, const Target& target, const Schedule& recursion,
                               std::optional<double> transferTime)
{
    const int burns = recursion.burnCount();
    requireInputs(problem, target, std::max(burns, 1), transferTime);
    if (burns < 1)
        throw Error("recursion schedule is empty: it must have >= 1 burn");
    for (const Burn& b : recursion.burns)
        if (!(std::isfinite(b.impulse) && b.impulse > 0.0))
            throw Error("recursion schedule impulse " + Reason(count(b.index)) + " = " + significant(b.impulse, Quantity::Speed, 4) +
                        ": it must be finite and > 0");
    requireInRange("recursion " + Reason(Symbol::Lambda), recursion.lambda, -limits::maxLambdaMagnitude, limits::maxLambdaMagnitude, Quantity::Lambda);

    OptimumReport report;
    report.recursion.status = Status::Ok;
    report.recursion.schedule = recursion;

    System base;
    base.problem = &problem;
    base.burns = burns;
    base.totalImpulse = requiredImpulse(problem, target);
    base.gap = problem.escapeSpeed() - problem.parkingPerigeeSpeed();
    const double tau = base.totalImpulse / (burns * problem.initialAcceleration());
    base.tau2 = tau * tau;

    // Start: the recursion's totals x_i, rescaled so that x_N = Delta-V_I.
    const double scaleToTotal = base.totalImpulse / recursion.totalImpulse;
    Eigen::VectorXd start(burns);
    double running = 0.0;
    for (int k = 0; k < burns; ++k) {
        running += recursion.burns[k].impulse * scaleToTotal;
        start[k] = running / base.totalImpulse;
    }

    // (3.2-13) + (3.2-14), multiplier fixed; G eliminated (see System).
    {
        System sys = base;
        sys.mode = System::Mode::FirstOrder;
        sys.lambda = recursion.lambda;
        Eigen::VectorXd y0 = start.head(burns - 1);
        finish(problem, sys, solveSystem(sys, y0), recursion, report.firstOrder);
    }

    // True optimum: x_1..x_{N-1} (x_N = Delta-V_I eliminated) and, with a T_s constraint, lambda.
    {
        System sys = base;
        sys.mode = System::Mode::TrueOptimum;
        sys.transferTime = transferTime;
        sys.lambda = 0.0;
        if (transferTime && burns < 2) {
            report.trueOptimum.status = Status::Infeasible;
            report.trueOptimum.reason = "a 1-burn escape has no coast: T_s is 0, not the requested " +
                                        Reason(significant(*transferTime, Quantity::Time, 4));
        } else {
            Eigen::VectorXd y0(sys.unknowns());
            for (int j = 0; j < burns - 1; ++j)
                y0[j] = start[j];
            if (transferTime) {
                const double slope = coastPeriodDerivative(problem, std::min(start[burns - 2] * base.totalImpulse, 0.999 * base.gap));
                sys.lambdaScale = base.tau2 / slope;
                y0[burns - 1] = recursion.lambda / sys.lambdaScale;
            }
            finish(problem, sys, solveSystem(sys, y0), recursion, report.trueOptimum);
        }
    }
    return report;
}

OptimumReport solveOptimum(const EscapeProblem& problem, const Target& target, int burns, std::optional<double> transferTime)
{
    requireInputs(problem, target, burns, transferTime);
    ScheduleResult recursion = transferTime ? solveForTransferTime(problem, target, burns, *transferTime)
                                            : solveForTarget(problem, target, burns, 0.0);
    if (!recursion.schedule) {
        OptimumReport report;
        report.recursion = recursion;
        const Reason why = "no recursion schedule to start from: " + recursion.reason;
        report.firstOrder.status = report.trueOptimum.status = recursion.status == Status::Ok ? Status::NoSolution : recursion.status;
        report.firstOrder.reason = report.trueOptimum.reason = why;
        return report;
    }
    OptimumReport report = solveOptimumFrom(problem, target, *recursion.schedule, transferTime);
    report.recursion = std::move(recursion);
    return report;
}

} // namespace perigee

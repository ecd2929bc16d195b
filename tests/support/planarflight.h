#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

// A planar multi-burn escape flown without the library: its own right-hand side and a plain
// fixed-step RK4 for the burns and the coasts, so that a test can check an integrated answer
// of core (verifySchedule, the departure flights) against a computation that shares none of its
// code. The rules are the thesis's and the ones verifySchedule documents:
// - the parking circle r = R, v = sqrt(mu/R), counter-clockwise, from angle `phase`;
// - constant thrust F, mass flow F/c, mass as the fraction m/m0, acceleration a0 / m (a0 = F/m0);
// - burn 1 ignites at t = 0; burn k > 1 has its thrust-acceleration centroid
//     t_c - t_start = tau - Tb / ln(tau / (tau - Tb)),  tau = c m_start / F,
//   on the perigee passage of the coast before it, predicted by Kepler's equation;
// - burns 1..N-1 last the given burn times; burn N ends where the specific energy reaches the
//   target (its start follows from its duration, iterated to a fixed point);
// - primer steering (2.3-5): the local horizontal at the flown centroid, rotated toward the
//   centre at |lambda-dot| (t - t_c), the frame iterated until the centroid's settles; or
//   tangent steering, along the velocity.
// SI throughout. Converged by step halving: a test flies twice with the steps doubled.
namespace perigee::flighttest {

using State = std::array<double, 4>; // x, y, vx, vy

struct PlanarFlightSpec {
    double mu = 0.0;                  // m^3/s^2
    double parkingRadius = 0.0;       // m
    double exhaustVelocity = 0.0;     // c, m/s
    double initialAcceleration = 0.0; // a0 = F/m0, m/s^2
    std::vector<double> burnTimes;    // s: burns 1..N-1 as flown, burn N's first guess
    double targetEnergy = 0.0;        // J/kg: burn N's cut-off, C3/2
    bool primer = true;               // false: tangent
    double primerRate = 0.0;          // |lambda-dot|, 1/s
    double phase = 0.0;               // rad: the ignition point on the circle
    int stepsPerBurn = 4000;          // RK4 steps over each burn
    int stepsPerCoast = 20000;        // RK4 steps over each coast
};

struct PlanarFlight {
    State finalState{};               // at the end of burn N
    double finalMass = 1.0;           // m/m0
    std::vector<double> burnTimes;    // s, as flown (burn N to its cut-off)
    double totalTime = 0.0;           // s, burn 1's ignition to burn N's end
};

inline double specificEnergy(double mu, const State& s)
{
    return 0.5 * (s[2] * s[2] + s[3] * s[3]) - mu / std::hypot(s[0], s[1]);
}

// The burn's time from ignition to its thrust-acceleration centroid: the mean of t weighted
// by a(t) = F / (m_s - mdot t) over [0, Tb], worked out in closed form.
inline double centroidOffset(double burnTime, double startAcceleration, double exhaustVelocity)
{
    const double tau = exhaustVelocity / startAcceleration;
    return tau - burnTime / std::log(tau / (tau - burnTime));
}

// Time to the next perigee passage of the ellipse through s (Kepler's equation).
inline double timeToPerigee(double mu, const State& s)
{
    const double r = std::hypot(s[0], s[1]);
    const double a = -mu / (2.0 * specificEnergy(mu, s));
    const double eSinE = (s[0] * s[2] + s[1] * s[3]) / std::sqrt(mu * a);
    const double eCosE = 1.0 - r / a;
    double meanAnomaly = std::atan2(eSinE, eCosE) - eSinE;
    if (meanAnomaly < 0.0)
        meanAnomaly += 2.0 * std::numbers::pi;
    return (2.0 * std::numbers::pi - meanAnomaly) / std::sqrt(mu / (a * a * a));
}

class PlanarFlyer {
public:
    explicit PlanarFlyer(const PlanarFlightSpec& spec) : m_spec(spec) {}

    PlanarFlight fly()
    {
        const double r0 = m_spec.parkingRadius;
        const double v0 = std::sqrt(m_spec.mu / r0);
        const double c = std::cos(m_spec.phase);
        const double s = std::sin(m_spec.phase);
        m_state = {r0 * c, r0 * s, -v0 * s, v0 * c};
        PlanarFlight out;
        const std::size_t count = m_spec.burnTimes.size();
        for (std::size_t k = 0; k < count; ++k)
            out.burnTimes.push_back(flyBurn(k, k + 1 == count));
        out.finalState = m_state;
        out.finalMass = m_mass;
        out.totalTime = m_time;
        return out;
    }

private:
    struct Frame {
        double radial[2];
        double horizontal[2];
    };

    // One RK4 step of the two-body field plus thrust a0/m(t) along the steering direction.
    State step(const State& x, double t, double h, bool thrusting) const
    {
        auto rhs = [&](const State& y, double time) {
            const double r = std::hypot(y[0], y[1]);
            const double g = -m_spec.mu / (r * r * r);
            State d{y[2], y[3], g * y[0], g * y[1]};
            if (thrusting) {
                const double mass = m_burnMass - m_spec.initialAcceleration / m_spec.exhaustVelocity * (time - m_burnStart);
                const double acc = m_spec.initialAcceleration / mass;
                double ux = 0.0;
                double uy = 0.0;
                if (m_spec.primer) {
                    const double angle = m_spec.primerRate * (time - m_centroid);
                    ux = std::cos(angle) * m_frame.horizontal[0] - std::sin(angle) * m_frame.radial[0];
                    uy = std::cos(angle) * m_frame.horizontal[1] - std::sin(angle) * m_frame.radial[1];
                } else {
                    const double v = std::hypot(y[2], y[3]);
                    ux = y[2] / v;
                    uy = y[3] / v;
                }
                d[2] += acc * ux;
                d[3] += acc * uy;
            }
            return d;
        };
        auto add = [](const State& a, const State& b, double f) {
            return State{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2], a[3] + f * b[3]};
        };
        const State k1 = rhs(x, t);
        const State k2 = rhs(add(x, k1, h / 2), t + h / 2);
        const State k3 = rhs(add(x, k2, h / 2), t + h / 2);
        const State k4 = rhs(add(x, k3, h), t + h);
        State y;
        for (int i = 0; i < 4; ++i)
            y[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        return y;
    }

    State integrate(State x, double from, double to, int steps, bool thrusting) const
    {
        const double h = (to - from) / steps;
        for (int i = 0; i < steps; ++i)
            x = step(x, from + i * h, h, thrusting);
        return x;
    }

    // From the centroid at time tc to the energy cut-off: steps of h, the last one shortened
    // by bisection so that the energy lands on the target. Returns the cut-off time.
    double toCutOff(State& x, double tc, double h) const
    {
        double t = tc;
        for (int i = 0; i < 100 * m_spec.stepsPerBurn; ++i) {
            const State next = step(x, t, h, true);
            if (specificEnergy(m_spec.mu, next) >= m_spec.targetEnergy) {
                double lo = 0.0;
                double hi = h;
                for (int j = 0; j < 200 && hi - lo > 1e-12 * h; ++j) {
                    const double mid = 0.5 * (lo + hi);
                    (specificEnergy(m_spec.mu, step(x, t, mid, true)) >= m_spec.targetEnergy ? hi : lo) = mid;
                }
                x = step(x, t, hi, true);
                return t + hi;
            }
            x = next;
            t += h;
        }
        throw std::runtime_error("the last burn does not reach the target energy");
    }

    // Burn k (0-based) flown from the coast before it; returns its duration.
    double flyBurn(std::size_t k, bool last)
    {
        double duration = m_spec.burnTimes[k];
        const double startAcceleration = m_spec.initialAcceleration / m_mass;
        const double perigee = k == 0 ? 0.0 : m_time + timeToPerigee(m_spec.mu, m_state);
        // The reference frame's first guess: the parking circle's at the centroid, or the
        // coast's perigee direction (the frame is measured on the flown burn below).
        double angle = k == 0 ? m_spec.phase + std::sqrt(m_spec.mu / std::pow(m_spec.parkingRadius, 3)) *
                                                   centroidOffset(duration, startAcceleration, m_spec.exhaustVelocity)
                              : perigeeAngle();
        m_frame = {{std::cos(angle), std::sin(angle)}, {-std::sin(angle), std::cos(angle)}};
        State end{};
        double start = 0.0;
        bool settled = false;
        for (int iteration = 0; iteration < 50 && !settled; ++iteration) {
            const double offset = centroidOffset(duration, startAcceleration, m_spec.exhaustVelocity);
            start = k == 0 ? 0.0 : perigee - offset;
            m_centroid = start + offset;
            m_burnStart = start;
            m_burnMass = m_mass;
            if (k > 0 && !(start > m_time))
                throw std::runtime_error("a burn starts before the one before it ends");
            State x = k == 0 ? m_state : integrate(m_state, m_time, start, m_spec.stepsPerCoast, false);
            const int half = m_spec.stepsPerBurn / 2;
            x = integrate(x, start, m_centroid, half, true);
            const double turn = measureFrame(x);
            double newDuration = duration;
            if (last) {
                newDuration = toCutOff(x, m_centroid, (duration - offset) / half) - start;
            } else {
                x = integrate(x, m_centroid, start + duration, half, true);
            }
            end = x;
            settled = std::abs(turn) < 1e-13 && std::abs(newDuration - duration) < 1e-9;
            duration = newDuration;
        }
        if (!settled)
            throw std::runtime_error("a burn's placement did not settle");
        m_state = end;
        m_mass -= m_spec.initialAcceleration / m_spec.exhaustVelocity * duration;
        m_time = start + duration;
        return duration;
    }

    // The state's osculating perigee direction (the eccentricity vector's angle).
    double perigeeAngle() const
    {
        const State& s = m_state;
        const double r = std::hypot(s[0], s[1]);
        const double rv = s[0] * s[2] + s[1] * s[3];
        const double v2 = s[2] * s[2] + s[3] * s[3];
        const double ex = ((v2 - m_spec.mu / r) * s[0] - rv * s[2]) / m_spec.mu;
        const double ey = ((v2 - m_spec.mu / r) * s[1] - rv * s[3]) / m_spec.mu;
        return std::atan2(ey, ex);
    }

    // Makes the frame the one of the flown centroid state; returns the angle it turned.
    double measureFrame(const State& atCentroid)
    {
        const double angle = std::atan2(atCentroid[1], atCentroid[0]);
        const double before = std::atan2(m_frame.radial[1], m_frame.radial[0]);
        m_frame = {{std::cos(angle), std::sin(angle)}, {-std::sin(angle), std::cos(angle)}};
        return std::remainder(angle - before, 2.0 * std::numbers::pi);
    }

    PlanarFlightSpec m_spec;
    State m_state{};
    double m_mass = 1.0;
    double m_time = 0.0;
    Frame m_frame{};
    double m_centroid = 0.0;
    double m_burnStart = 0.0;
    double m_burnMass = 1.0;
};

inline PlanarFlight flyPlanar(const PlanarFlightSpec& spec) { return PlanarFlyer(spec).fly(); }

// The unit outgoing asymptote of the hyperbola through s: true anomaly acos(-1/e) from the
// eccentricity vector, counter-clockwise.
inline std::array<double, 2> asymptote(double mu, const State& s)
{
    const double r = std::hypot(s[0], s[1]);
    const double rv = s[0] * s[2] + s[1] * s[3];
    const double v2 = s[2] * s[2] + s[3] * s[3];
    const double ex = ((v2 - mu / r) * s[0] - rv * s[2]) / mu;
    const double ey = ((v2 - mu / r) * s[1] - rv * s[3]) / mu;
    const double e = std::hypot(ex, ey);
    const double anomaly = std::atan2(ey, ex) + std::acos(-1.0 / e);
    return {std::cos(anomaly), std::sin(anomaly)};
}

} // namespace perigee::flighttest

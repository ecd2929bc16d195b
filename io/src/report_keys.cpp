#include "perigee/io/report.h"

#include "perigee/io/departure_report.h"

#include "report_common.h"

namespace perigee::io {

QString commonJsonKeys()
{
    return QStringLiteral("units{speed, distance, lambda, gravitational_parameter, acceleration, time, period, c3}, unit_system, "
                          "problem{mu, parking_radius, fw, isp_s, exhaust_velocity, circular_speed, escape_speed}");
}

QString jsonKeys(const QString& command)
{
    if (command == QLatin1String("schedule"))
        return columns::keyList(report::scheduleJsonKeys());
    if (command == QLatin1String("limits"))
        return report::limitsJsonKeys();
    if (command == QLatin1String("tradeoff"))
        return report::tradeoffJsonKeys();
    if (command == QLatin1String("best"))
        return report::bestJsonKeys();
    if (command == QLatin1String("optimum"))
        return report::optimumJsonKeys();
    if (command == QLatin1String("verify"))
        return report::verifyJsonKeys();
    if (command == QLatin1String("families")) {
        const QString point = QStringLiteral("n, status, gravity_loss, transfer_time_h, short_burn_ok");
        return QStringLiteral("max_burn_time_s, scan[n, points[vinf, dv1, transfer_time_h, gravity_loss, short_burn_ok]], "
                              "by_burns[vinf, optimal[%1], approximate[%1]]")
            .arg(point);
    }
    if (command == QLatin1String("design"))
        return columns::keyList(report::targetJsonKeys()) + QStringLiteral(
                            ", required_total_time_h, perigee_floor_altitude, designs[n, status, reason, gravity_loss, "
                            "tangent_loss, robbins_loss, verify_loss, propellant_fraction, total_time_h, iterations, evaluations, "
                            "function_evaluations, kkt_residual, start, burns[k, ignition_time_s, centroid_offset_s, burn_time_s, "
                            "delivered_dv, gravity_loss, perigee_altitude, apogee_altitude, min_perigee_altitude, "
                            "steering[t_s, pitch_deg]]]");
    if (command == QLatin1String("depart"))
        return departureJsonKeys(); // from the departure report's own column lists
    if (command == QLatin1String("tgo"))
        return report::tgoJsonKeys();
    return {};
}

} // namespace perigee::io

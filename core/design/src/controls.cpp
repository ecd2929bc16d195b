#include "controls.h"

#include <Eigen/Dense>

namespace perigee::design {

std::size_t Layout::burnOf(int j) const
{
    int first = 0;
    for (int k = 0; k < burns; ++k) {
        const int width = (k > 0 ? 1 : 0) + (k + 1 < burns ? 1 : 0) + order + 1;
        if (j < first + width)
            return static_cast<std::size_t>(k);
        first += width;
    }
    return static_cast<std::size_t>(burns - 1);
}

std::vector<double> Layout::pack(const std::vector<BurnControl>& controls) const
{
    std::vector<double> x;
    for (int k = 0; k < burns; ++k) {
        const BurnControl& c = controls[static_cast<std::size_t>(k)];
        if (k > 0)
            x.push_back(c.ignitionOffset);
        if (k + 1 < burns)
            x.push_back(c.burnTime);
        for (int j = 0; j <= order; ++j)
            x.push_back(j < static_cast<int>(c.pitch.size()) ? c.pitch[static_cast<std::size_t>(j)] : 0.0);
    }
    return x;
}

std::vector<BurnControl> Layout::unpack(const double* x) const
{
    std::vector<BurnControl> controls(static_cast<std::size_t>(burns));
    int i = 0;
    for (int k = 0; k < burns; ++k) {
        BurnControl& c = controls[static_cast<std::size_t>(k)];
        if (k > 0)
            c.ignitionOffset = x[i++];
        if (k + 1 < burns)
            c.burnTime = x[i++];
        c.pitch.assign(x + i, x + i + order + 1);
        i += order + 1;
        c.pitchTimeScale = pitchScales[static_cast<std::size_t>(k)];
    }
    return controls;
}

std::vector<double> fitPitch(const std::vector<std::pair<double, double>>& samples, double scale, int order)
{
    const int rows = static_cast<int>(samples.size());
    Eigen::MatrixXd a(rows, order + 1);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < rows; ++i) {
        const double s = 2.0 * samples[static_cast<std::size_t>(i)].first / scale - 1.0;
        double p = 1.0;
        for (int j = 0; j <= order; ++j, p *= s)
            a(i, j) = p;
        b(i) = samples[static_cast<std::size_t>(i)].second;
    }
    const Eigen::VectorXd coefficients = a.colPivHouseholderQr().solve(b);
    return {coefficients.data(), coefficients.data() + coefficients.size()};
}

std::vector<BurnControl> scaledControls(const std::vector<BurnControl>& controls, const ScaledUnits& units)
{
    std::vector<BurnControl> out;
    for (const BurnControl& b : controls)
        out.push_back({b.ignitionOffset / units.time, b.burnTime / units.time, b.pitch, b.pitchTimeScale / units.time});
    return out;
}

BurnControl siControl(const BurnControl& control, const ScaledUnits& units)
{
    return {control.ignitionOffset * units.time, control.burnTime * units.time, control.pitch,
            control.pitchTimeScale * units.time};
}

} // namespace perigee::design

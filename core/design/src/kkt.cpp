#include "nlp.h"

#include <Eigen/Dense>

namespace perigee::design {

double kktResidual(Nlp& nlp, const std::vector<double>& x, const Bounds& bounds)
{
    nlp.evaluate(x.data(), true);
    const int n = nlp.layout.size();
    std::vector<Eigen::VectorXd> active;
    for (int i = 0; i < nlp.inequalityCount; ++i)
        if (nlp.inequalities[static_cast<std::size_t>(i)] > -1e-7)
            active.emplace_back(Eigen::Map<const Eigen::VectorXd>(&nlp.inequalityJacobian[static_cast<std::size_t>(i * n)], n));
    if (nlp.requiredTime)
        active.emplace_back(Eigen::Map<const Eigen::VectorXd>(nlp.equalityGradient.data(), n));
    for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        if (x[uj] <= bounds.lower[uj] + 1e-12 || x[uj] >= bounds.upper[uj] - 1e-12)
            active.push_back(Eigen::VectorXd::Unit(n, j));
    }
    const Eigen::Map<const Eigen::VectorXd> g(nlp.gradient.data(), n);
    Eigen::VectorXd r = g;
    if (!active.empty()) {
        Eigen::MatrixXd a(n, static_cast<Eigen::Index>(active.size()));
        for (std::size_t i = 0; i < active.size(); ++i)
            a.col(static_cast<Eigen::Index>(i)) = active[i];
        const Eigen::VectorXd lambda = a.colPivHouseholderQr().solve(-g);
        r = g + a * lambda;
    }
    return r.cwiseAbs().maxCoeff();
}

} // namespace perigee::design

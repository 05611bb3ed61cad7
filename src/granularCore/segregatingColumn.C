#include "segregatingColumn.H"
#include "inputError.H"
#include "vanLeerLimiter.H"

#include <algorithm>
#include <cmath>

namespace granularCore
{

void segregationSettings::validate() const
{
    requirePositive("segregation.endTime", endTime);
    requirePositive("segregation.maxDeltaT", maxDeltaT);
    requirePositive("segregation.cfl", cfl);
    requireInRange("segregation.cfl", cfl, 0, 1);
    if (shearInterval < 1)
    {
        throw inputError("segregation.shearInterval", "must be >= 1");
    }
    requireFinite("segregation.writeInterval", writeInterval);
    if (writeInterval < 0)
    {
        throw inputError("segregation.writeInterval", "must be >= 0");
    }
    if (shear == shearModel::uniform)
    {
        requireFinite("segregation.gammaDot", gammaDot);
        if (gammaDot < 0)
        {
            throw inputError("segregation.gammaDot", "must be >= 0");
        }
    }
}


segregatingColumn::segregatingColumn
(
    const mixtureRheology& mixture,
    const columnSettings& column,
    const segregationClosure& closure,
    const segregationSettings& settings
)
:
    mixture_(mixture),
    column_(column),
    closure_(closure),
    settings_(settings)
{
    column_.grading = columnSettings::meshGrading::uniform;
    closure_.frictionRatio = segregationClosure::contactFrictionRatio(mixture_);
    column_.validate();
    closure_.validate();
    settings_.validate();
}


Eigen::VectorXd segregatingColumn::centres() const
{
    const int N = column_.nCells;
    const double dz = column_.H/N;
    Eigen::VectorXd zc(N);
    for (int j = 0; j < N; ++j)
    {
        zc(j) = (j + 0.5)*dz;
    }
    return zc;
}


columnStatus segregatingColumn::shearRate
(
    const Eigen::VectorXd& C,
    Eigen::VectorXd& gammaDot,
    columnResult& work
) const
{
    const int N = column_.nCells;
    if (settings_.shear == segregationSettings::shearModel::uniform)
    {
        gammaDot.setConstant(N + 1, settings_.gammaDot);
        return columnStatus::flowing;
    }

    const Eigen::VectorXd zc = centres();
    const std::vector<double> z(zc.data(), zc.data() + N);
    std::vector<double> c(C.data(), C.data() + N);
    for (double& x : c)
    {
        x = std::min(1.0, std::max(0.0, x));    // round-off only
    }
    const concentrationProfile profile = concentrationProfile::table(z, c, "C_i");
    const inclinedColumn col(mixture_, profile, column_);
    col.solve(work);
    if (work.status == columnStatus::flowing)
    {
        gammaDot = work.gammaDot;
    }
    else
    {
        gammaDot.setZero(N + 1);
    }
    return work.status;
}


segregationSample segregatingColumn::sample(double t, const Eigen::VectorXd& C) const
{
    const Eigen::VectorXd zc = centres();
    const double sumI = C.sum();
    const double sumR = double(C.size()) - sumI;
    const double comI = sumI > 0 ? zc.dot(C)/sumI : 0;
    const double comR = sumR > 0 ? (zc.sum() - zc.dot(C))/sumR : 0;
    return {t, comI, comR, (comI - comR)/(0.5*column_.H)};
}


segregationResult segregatingColumn::run(const Eigen::VectorXd& C0) const
{
    const int N = column_.nCells;
    if (C0.size() != N)
    {
        throw inputError
        (
            "segregation.initial",
            "needs " + std::to_string(N) + " cell values, got "
          + std::to_string(C0.size())
        );
    }
    for (int j = 0; j < N; ++j)
    {
        requireInRange("segregation.initial", C0(j), 0, 1);
    }

    const species& rock = mixture_.rock();
    const species& ice = mixture_.ice();
    const double dz = column_.H/N;

    segregationResult r;
    r.zc = centres();
    Eigen::VectorXd C = C0, Cstar(N), gd(N + 1), q(N + 1), D(N + 1), F(N + 1);
    tridiagonalSystem sys;
    sys.lower.resize(N);
    sys.diag.resize(N);
    sys.upper.resize(N);
    sys.rhs.resize(N);

    double t = 0;
    double nextWrite = 0;
    long sinceShear = settings_.shearInterval;   // solve on the first step

    while (true)
    {
        if (sinceShear >= settings_.shearInterval)
        {
            r.status = shearRate(C, gd, r.column);
            ++r.columnSolves;
            sinceShear = 0;
            if (r.status == columnStatus::noSteadyState)
            {
                r.message = r.column.message;
                break;
            }
        }

        if (t >= nextWrite - 1e-12*settings_.endTime)
        {
            r.series.push_back(sample(t, C));
            nextWrite = t + settings_.writeInterval;
        }
        if (t >= settings_.endTime*(1 - 1e-14))
        {
            break;
        }

        // Face velocities of the segregation and diffusivities (interior
        // faces 1..N-1; the base and surface carry no flux)
        double qMax = 0;
        q.setZero();
        D.setZero();
        const bool haveP = r.column.P.size() == N + 1;
        for (int k = 1; k < N; ++k)
        {
            const double Cf = 0.5*(C(k-1) + C(k));
            const double m = closure_.rate
            (
                gd(k), haveP ? r.column.P(k) : 0,
                mixture_.density(Cf), mixture_.diameter(Cf)
            );
            q(k) = m*closure_.length(rock, ice, Cf);
            D(k) = closure_.diffusivity(rock, ice, Cf, m);
            qMax = std::max(qMax, std::abs(q(k)));
        }

        const bool muscl =
            settings_.scheme == segregationSettings::fluxScheme::vanLeer;
        double dt = std::min(settings_.maxDeltaT, settings_.endTime - t);
        if (qMax > 0)
        {
            dt = std::min(dt, (muscl ? 0.5 : 1.0)*settings_.cfl*dz/(2*qMax));
        }

        // Explicit segregation (upwinded product flux; vanLeer: limited
        // reconstructions of the two cell values at the face)
        F.setZero();
        for (int k = 1; k < N; ++k)
        {
            double a = C(k-1), b = C(k);
            if (muscl)
            {
                // Face value from cell j towards its neighbour across the
                // face (dir +1: up, -1: down); first order at the walls
                auto face = [&](int j, int dir)
                {
                    const int back = j - dir;
                    if (back < 0 || back >= N)
                    {
                        return C(j);
                    }
                    return vanLeerFace(C(j), C(j) - C(back), C(j + dir) - C(j));
                };
                a = face(k-1, +1);
                b = face(k, -1);
            }
            F(k) = std::max(q(k), 0.0)*a*(1 - b) + std::min(q(k), 0.0)*b*(1 - a);
        }
        for (int j = 0; j < N; ++j)
        {
            Cstar(j) = C(j) - dt/dz*(F(j+1) - F(j));
        }

        // Implicit diffusion
        const double s = dt/(dz*dz);
        for (int j = 0; j < N; ++j)
        {
            const double rl = s*D(j), ru = s*D(j+1);
            sys.lower(j) = -rl;
            sys.upper(j) = -ru;
            sys.diag(j) = 1 + rl + ru;
            sys.rhs(j) = Cstar(j);
        }
        solveTridiagonal(sys, C);

        t += dt;
        ++r.steps;
        ++sinceShear;
    }

    // Final column on the final concentration
    if (r.status != columnStatus::noSteadyState)
    {
        r.status = shearRate(C, gd, r.column);
        ++r.columnSolves;
        r.message = r.column.message;
        if (r.series.empty() || r.series.back().t < t)
        {
            r.series.push_back(sample(t, C));
        }
    }
    r.Ci = C;
    return r;
}

} // End namespace granularCore

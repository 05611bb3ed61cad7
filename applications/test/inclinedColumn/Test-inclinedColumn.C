/*---------------------------------------------------------------------------*\
  rockIceFoam: verification of the steady inclined-column solver
  (granularCore::inclinedColumn, the engine of ngfColumn)

  - local model, one species: against the exact Bagnold profile
  - NGF on a segregated creeping layer: order by refinement and the
    non-local creep below the yield of the rock-rich base
  - the direct tridiagonal solves (Thomas, twisted) against Eigen's SparseLU
  - Richardson extrapolation of N and 2N (richardsonColumn): the exact
    h^2 error of the graded Bagnold profile removed to round-off, fourth
    order on a smooth NGF profile, no harm on the sharp C_i step
\*---------------------------------------------------------------------------*/

#include "inclinedColumn.H"
#include "richardsonColumn.H"
#include "fluidity.H"
#include "inputError.H"
#include "inputErrorKey.H"

#include <Eigen/Sparse>
#include <gtest/gtest.h>
#include <array>
#include <cmath>
#include <iostream>

using namespace granularCore;

namespace
{

const double deg = M_PI/180;
const muILaw rockLaw = table1("gravityDriven", 0.6);
const muILaw iceLaw = table1("gravityDriven", 0.01);

// Pure rock, H = 0.1 m at 25 deg: local by default, NGF with lambda > 0;
// Solver: inclinedColumn, or richardsonColumn (the same constructor)
template<class Solver = inclinedColumn>
columnResult solveRock
(
    int N,
    columnSettings::meshGrading grading,
    double lambda = 0,
    columnSettings::baseFluidity base = columnSettings::baseFluidity::zero
)
{
    static const mixtureRheology rock =
        mixtureRheology::oneSpecies({0.005, 2500}, rockLaw);
    static const concentrationProfile C = concentrationProfile::uniform(0);
    columnSettings s;
    s.theta = 25*deg;
    s.H = 0.1;
    s.lambda = lambda;
    s.nCells = N;
    s.grading = grading;
    s.base = base;
    return Solver(rock, C, s).solve();
}

double maxAbsErrorToBagnold(const columnResult& r)
{
    const bagnoldProfile exact(rockLaw, 0.005, 0.1, 0.6, 9.81, 25*deg);
    double e = 0;
    for (Eigen::Index j = 0; j < r.z.size(); ++j)
    {
        e = std::max(e, std::abs(r.u(j) - exact.velocity(r.z(j))));
    }
    return e;
}

// The segregated creeping case of Cui et al. Fig. 6a-c in idealised form:
// R = 0.7, C_i = 0.3 below and 0.95 above mid-height, theta = 16 deg
struct creepCase
{
    mixtureRheology mixture
    {
        {0.005, 2500}, {0.005/0.7, 1000}, rockLaw, iceLaw, iceLaw
    };
    concentrationProfile C = concentrationProfile::step(0.05, 0.3, 0.95);

    columnResult solve(int N, double lambda) const
    {
        columnSettings s;
        s.theta = 16*deg;
        s.H = 0.1;
        s.lambda = lambda;
        s.nCells = N;
        return inclinedColumn(mixture, C, s).solve();
    }
};

// Observed orders of u by refinement from four nested meshes N0, 2 N0,
// 4 N0, 8 N0 (the nodes of N are nodes of 2N, so differences are taken at
// the common nodes): log2 of the ratio of successive max differences
std::array<double, 2> nestedOrders(const columnResult (&r)[4], int N0)
{
    auto diff = [&](int k)
    {
        double d = 0;
        for (int j = 0; j <= N0; ++j)
        {
            d = std::max(d, std::abs(r[k].u(j << k) - r[k+1].u(j << (k+1))));
        }
        return d;
    };
    return {std::log2(diff(0)/diff(1)), std::log2(diff(1)/diff(2))};
}

} // End anonymous namespace


TEST(bagnold, maxRelativeErrorBelow1e3At400Cells)
{
    const columnResult r = solveRock(400, columnSettings::meshGrading::surface);
    ASSERT_EQ(r.status, columnStatus::flowing) << r.message;
    const bagnoldProfile exact(rockLaw, 0.005, 0.1, 0.6, 9.81, 25*deg);
    double maxRel = 0;
    for (Eigen::Index j = 1; j < r.z.size(); ++j)
    {
        const double ue = exact.velocity(r.z(j));
        maxRel = std::max(maxRel, std::abs(r.u(j) - ue)/ue);
    }
    RecordProperty("maxRelativeError", std::to_string(maxRel));
    EXPECT_LT(maxRel, 1e-3);
    // Uniform I through the layer (local limit)
    for (Eigen::Index j = 0; j + 1 < r.z.size(); ++j)
    {
        EXPECT_NEAR(r.I(j), exact.inertialNumber, 1e-9);
    }
}


TEST(bagnold, secondOrderOverThreeRefinements)
{
    double e[4];
    int N = 50;
    for (double& ek : e)
    {
        ek = maxAbsErrorToBagnold(solveRock(N, columnSettings::meshGrading::surface));
        N *= 2;
    }
    for (int k = 0; k < 3; ++k)
    {
        const double order = std::log2(e[k]/e[k+1]);
        EXPECT_GE(order, 1.8) << "refinement " << k;
        EXPECT_LE(order, 2.2) << "refinement " << k;
    }
}


TEST(bagnold, uniformMeshConvergesButLosesOrderAtTheFreeSurface)
{
    // Without grading, G_loc ~ sqrt(H - z) limits the trapezoid rule to
    // order 1.5: the reason the surface-graded mesh is the default
    const double e1 = maxAbsErrorToBagnold(solveRock(200, columnSettings::meshGrading::uniform));
    const double e2 = maxAbsErrorToBagnold(solveRock(400, columnSettings::meshGrading::uniform));
    const double order = std::log2(e1/e2);
    EXPECT_GT(order, 1.3);
    EXPECT_LT(order, 1.7);
}


TEST(ngf, secondOrderByRefinementOnSegregatedCreepingLayer)
{
    // Richardson estimate from nested meshes: the nodes of N are nodes of
    // 2N and 4N, so differences are taken at common nodes
    const creepCase c;
    const int N0 = 100;
    columnResult r[4];
    for (int k = 0; k < 4; ++k)
    {
        r[k] = c.solve(N0 << k, 0.4);
        ASSERT_EQ(r[k].status, columnStatus::flowing) << r[k].message;
    }
    const std::array<double, 2> orders = nestedOrders(r, N0);
    for (int k = 0; k < 2; ++k)
    {
        EXPECT_GE(orders[k], 1.8) << "refinement " << k;
        EXPECT_LE(orders[k], 2.2) << "refinement " << k;
    }
}


TEST(ngf, creepingBaseIsNonLocal)
{
    const creepCase c;
    const columnResult ngf = c.solve(400, 0.4);
    const columnResult local = c.solve(400, 0);
    ASSERT_EQ(ngf.status, columnStatus::flowing);
    ASSERT_EQ(local.status, columnStatus::flowing);

    // The base is rock-rich and below its yield: mu1bar > tan(theta) there
    EXPECT_GT(ngf.mu1(10), std::tan(16*deg));
    EXPECT_LT(ngf.mu1(390), std::tan(16*deg));

    int creepNodes = 0;
    for (Eigen::Index j = 1; j < ngf.z.size(); ++j)
    {
        if (ngf.z(j) < 0.05)
        {
            EXPECT_EQ(local.u(j), 0) << "local creep at z = " << ngf.z(j);
            EXPECT_GT(ngf.G(j), 0) << "no fluidity at z = " << ngf.z(j);
            ++creepNodes;
        }
    }
    EXPECT_GT(creepNodes, 50);
    // Creep is slow compared with the flowing top, but not negligible
    const double uMid = ngf.u(ngf.z.size()/2);
    const double uTop = ngf.u(ngf.z.size() - 1);
    EXPECT_GT(uMid/uTop, 1e-4);
    EXPECT_LT(uMid/uTop, 0.5);
    // G stays non-negative and the profile monotone
    for (Eigen::Index j = 1; j < ngf.z.size(); ++j)
    {
        EXPECT_GE(ngf.G(j), 0);
        EXPECT_GE(ngf.u(j), ngf.u(j-1));
    }
}


TEST(ngf, approachesLocalModelAsLambdaVanishes)
{
    const mixtureRheology rock = mixtureRheology::oneSpecies({0.005, 2500}, rockLaw);
    const concentrationProfile C = concentrationProfile::uniform(0);
    columnSettings s;
    s.theta = 25*deg;
    s.H = 0.1;
    s.nCells = 4000;
    const bagnoldProfile exact(rockLaw, 0.005, 0.1, 0.6, 9.81, 25*deg);
    double previous = 1;
    for (double lambda : {0.4, 0.1, 0.02})
    {
        s.lambda = lambda;
        const columnResult r = inclinedColumn(rock, C, s).solve();
        const double rel = std::abs(r.u(s.nCells)/exact.velocity(0.1) - 1);
        EXPECT_LT(rel, previous);
        previous = rel;
    }
    EXPECT_LT(previous, 0.02);
}


TEST(tables, anotherSlopeAndLambdaOnTheSameTablesEqualANewColumn)
{
    // A column's tables serve every slope and lambda: the result equals,
    // bit for bit, that of a column constructed at that slope and lambda
    const creepCase c;
    using base = columnSettings::baseFluidity;
    for (const base b : {base::zero, base::local, base::zeroGradient})
    {
        for (const double lambda0 : {0.0, 0.4})
        {
            columnSettings s;
            s.theta = 16*deg;
            s.H = 0.1;
            s.nCells = 97;
            s.lambda = lambda0;
            s.base = b;
            s.grading = columnSettings::meshGrading::surface;
            const inclinedColumn shared(c.mixture, c.C, s);
            for (const double thetaDeg : {15.0, 18.0, 21.0, 30.0})
            {
                const double lambda = lambda0 > 0 ? 0.7 : 0;
                columnSettings t = s;
                t.theta = thetaDeg*deg;
                t.lambda = lambda;
                const columnResult fresh = inclinedColumn(c.mixture, c.C, t).solve();
                columnResult r;
                shared.solve(r, thetaDeg*deg, lambda);
                ASSERT_EQ(int(r.status), int(fresh.status)) << thetaDeg;
                EXPECT_EQ(r.message, fresh.message);
                EXPECT_EQ(r.zNoSteadyState, fresh.zNoSteadyState);
                for (const auto& v :
                {
                    std::make_pair(&r.u, &fresh.u), std::make_pair(&r.G, &fresh.G),
                    std::make_pair(&r.I, &fresh.I), std::make_pair(&r.P, &fresh.P),
                    std::make_pair(&r.gammaDot, &fresh.gammaDot)
                })
                {
                    EXPECT_TRUE(*v.first == *v.second) << thetaDeg << " deg";
                }
            }
            // The other model's lambda, or a slope out of range: refused
            EXPECT_EQ
            (
                rockIceTest::keyOf([&]
                {
                    columnResult r;
                    shared.solve(r, 16*deg, lambda0 > 0 ? 0 : 0.4);
                }),
                "lambda"
            );
            EXPECT_EQ
            (
                rockIceTest::keyOf([&]
                {
                    columnResult r;
                    shared.solve(r, 95*deg, lambda0);
                }),
                "theta"
            );
        }
    }
}


TEST(tridiagonal, twistedSolveMatchesSparseLUAtEverySize)
{
    // Diagonally dominant, unsymmetric, sizes around the middle-row cases
    for (const int n : {1, 2, 3, 4, 5, 6, 7, 64, 1131})
    {
        tridiagonalSystem sys;
        sys.lower.resize(n);
        sys.diag.resize(n);
        sys.upper.resize(n);
        sys.rhs.resize(n);
        for (int i = 0; i < n; ++i)
        {
            sys.lower(i) = i > 0 ? -1.0 - 0.3*std::sin(1.7*i) : 0;
            sys.upper(i) = i + 1 < n ? -1.0 - 0.2*std::cos(0.9*i) : 0;
            sys.diag(i) = 2.6 + 0.5*std::sin(0.31*i);
            sys.rhs(i) = std::cos(0.13*i) + 0.1*i;
        }
        Eigen::SparseMatrix<double> A(n, n);
        std::vector<Eigen::Triplet<double>> t;
        for (int i = 0; i < n; ++i)
        {
            t.emplace_back(i, i, sys.diag(i));
            if (i > 0) t.emplace_back(i, i - 1, sys.lower(i));
            if (i + 1 < n) t.emplace_back(i, i + 1, sys.upper(i));
        }
        A.setFromTriplets(t.begin(), t.end());
        Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
        const Eigen::VectorXd ref = lu.solve(sys.rhs);

        Eigen::VectorXd x(n + 1);
        x(0) = -7;   // a segment of a larger vector: its head untouched
        solveTridiagonalTwisted(sys, x.tail(n));
        EXPECT_EQ(x(0), -7);
        EXPECT_LT
        (
            (x.tail(n) - ref).lpNorm<Eigen::Infinity>(),
            1e-13*ref.lpNorm<Eigen::Infinity>()
        ) << "n = " << n;
    }
}


TEST(tridiagonal, directSolveMatchesSparseLU)
{
    const creepCase c;
    columnSettings s;
    s.theta = 16*deg;
    s.H = 0.1;
    s.nCells = 64;
    const inclinedColumn col(c.mixture, c.C, s);
    tridiagonalSystem sys;
    col.assemble(sys);

    const int n = s.nCells;
    Eigen::SparseMatrix<double> A(n, n);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i)
    {
        t.emplace_back(i, i, sys.diag(i));
        if (i > 0) t.emplace_back(i, i - 1, sys.lower(i));
        if (i + 1 < n) t.emplace_back(i, i + 1, sys.upper(i));
    }
    A.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    const Eigen::VectorXd ref = lu.solve(sys.rhs);

    Eigen::VectorXd x(n);
    solveTridiagonal(sys, x);
    EXPECT_LT((x - ref).lpNorm<Eigen::Infinity>(), 1e-12*ref.lpNorm<Eigen::Infinity>());
    // Symmetric M-matrix: off-diagonals non-positive, lower(i) = upper(i-1)
    for (int i = 1; i < n; ++i)
    {
        EXPECT_LE(sys.lower(i), 0);
        EXPECT_DOUBLE_EQ(sys.lower(i), sys.upper(i-1));
    }
}


TEST(outcome, staticAndAcceleratingLayersAreReported)
{
    const creepCase c;
    columnSettings s;
    s.H = 0.1;
    s.nCells = 100;

    // Below the ice yield everywhere: the zero profile
    s.theta = std::atan(0.14);
    columnResult r = inclinedColumn(c.mixture, c.C, s).solve();
    EXPECT_EQ(r.status, columnStatus::staticLayer);
    EXPECT_EQ(r.u.maxCoeff(), 0);
    EXPECT_NE(r.message.find("static"), std::string::npos);

    // Above mu2bar of the ice-rich top (0.44) but below that of the rock-rich
    // base: no steady state, located at the step
    s.theta = std::atan(0.45);
    r = inclinedColumn(c.mixture, c.C, s).solve();
    EXPECT_EQ(r.status, columnStatus::noSteadyState);
    EXPECT_NEAR(r.zNoSteadyState, 0.05, 1e-12);
    EXPECT_NE(r.message.find("no steady state"), std::string::npos);
}


TEST(settings, outOfRangeSettingsAreRejectedByName)
{
    const creepCase c;
    auto keyFor = [&](columnSettings s)
    {
        try
        {
            inclinedColumn(c.mixture, c.C, s);
        }
        catch (const inputError& e)
        {
            return e.key();
        }
        return std::string("<no error>");
    };
    columnSettings ok;
    ok.theta = 16*deg;
    ok.H = 0.1;
    EXPECT_EQ(keyFor(ok), "<no error>");
    columnSettings s = ok; s.theta = 95*deg; EXPECT_EQ(keyFor(s), "theta");
    s = ok; s.H = 0; EXPECT_EQ(keyFor(s), "H");
    s = ok; s.phi = 1.5; EXPECT_EQ(keyFor(s), "phi");
    s = ok; s.lambda = -0.1; EXPECT_EQ(keyFor(s), "lambda");
    s = ok; s.nCells = 1; EXPECT_EQ(keyFor(s), "nCells");
}


TEST(concentrationProfile, exactIntegralsAndOneSidedValues)
{
    const concentrationProfile step = concentrationProfile::step(0.05, 0.3, 0.95);
    EXPECT_NEAR(step.integral(0, 0.1), 0.05*0.3 + 0.05*0.95, 1e-15);
    EXPECT_DOUBLE_EQ(step.valueBelow(0.05), 0.3);
    EXPECT_DOUBLE_EQ(step.valueAbove(0.05), 0.95);

    const concentrationProfile t =
        concentrationProfile::table({0.0, 0.02, 0.1}, {0.2, 0.6, 1.0});
    // Trapezoids of the two linear pieces, and constant beyond the ends
    EXPECT_NEAR(t.integral(0, 0.1), 0.02*0.4 + 0.08*0.8, 1e-15);
    EXPECT_NEAR(t.integral(-0.01, 0), 0.01*0.2, 1e-15);
    EXPECT_NEAR(t.value(0.06), 0.8, 1e-15);
    EXPECT_EQ(t.breakpoints(0, 0.1).size(), 1u);

    EXPECT_THROW(concentrationProfile::table({0.0, 0.0}, {0.1, 0.2}), inputError);
    EXPECT_THROW(concentrationProfile::table({0.0, 0.1}, {0.1, NAN}), inputError);
    EXPECT_THROW(concentrationProfile::uniform(1.01), inputError);
}


// Validation options (validation/profiles, validation/accuracyCost):
// concentration-weighted mixture coefficients and a solid fraction profile

TEST(mixtureWeights, concentrationWeightingIsTheConcentrationSumOfTheSinglePhaseLaws)
{
    const muILaw ri = table1("gravityDriven", 0.1);
    mixtureRheology m({0.01, 2500}, {0.005, 1000}, rockLaw, iceLaw, ri);   // R = 2
    EXPECT_EQ(m.weights(), mixtureRheology::weighting::contactProbability);
    const muILaw cp = m.law(0.3);
    m.setWeights(mixtureRheology::weighting::concentration);
    for (double Ci : {0.0, 0.3, 0.5, 1.0})
    {
        const muILaw l = m.law(Ci);
        EXPECT_NEAR(l.mu1, Ci*iceLaw.mu1 + (1 - Ci)*rockLaw.mu1, 1e-15);
        EXPECT_NEAR(l.mu2, Ci*iceLaw.mu2 + (1 - Ci)*rockLaw.mu2, 1e-15);
        EXPECT_NEAR(l.I0, Ci*iceLaw.I0 + (1 - Ci)*rockLaw.I0, 1e-15);
    }
    // Not the contact-probability law (R = 2: ice is small, p_i > C_i)
    EXPECT_GT(std::abs(m.law(0.3).mu1 - cp.mu1), 0.01);

    // Cross-check with Eqs. 3-5: for R = 1, p_k = C_k, so a rock-ice law
    // equal to the mean of the two single-phase laws makes Eq. 2 the
    // concentration-weighted sum
    const muILaw mean = weightedSum(0.5, rockLaw, 0.5, iceLaw, 0, iceLaw);
    const mixtureRheology eq({0.005, 2500}, {0.005, 1000}, rockLaw, iceLaw, mean);
    mixtureRheology cw = eq;
    cw.setWeights(mixtureRheology::weighting::concentration);
    for (double Ci : {0.1, 0.45, 0.9})
    {
        EXPECT_NEAR(eq.law(Ci).mu1, cw.law(Ci).mu1, 1e-14);
        EXPECT_NEAR(eq.law(Ci).I0, cw.law(Ci).I0, 1e-14);
    }
}


TEST(solidFraction, uniformProfileEqualsTheConstantPhi)
{
    const creepCase c;
    const concentrationProfile phi = concentrationProfile::uniform(0.6);
    for (double lambda : {0.0, 0.4})
    {
        columnSettings s;
        s.theta = 16*deg;
        s.H = 0.1;
        s.lambda = lambda;
        s.nCells = 200;
        const columnResult a = inclinedColumn(c.mixture, c.C, s).solve();
        const columnResult b = inclinedColumn(c.mixture, c.C, s, &phi).solve();
        ASSERT_EQ(b.status, columnStatus::flowing) << b.message;
        EXPECT_LT((a.u - b.u).lpNorm<Eigen::Infinity>(), 1e-12*a.u.maxCoeff());
        EXPECT_LT((a.P - b.P).lpNorm<Eigen::Infinity>(), 1e-12*a.P.maxCoeff());
    }
}


TEST(solidFraction, linearProfileGivesTheExactPressureAndLocalVelocity)
{
    // One species (rock), phi(z) = 0.5 + z (z in m): P = rho g cos(theta)
    // (0.5 (H - z) + (H^2 - z^2)/2) exactly; the local velocity
    // u = mu int_0^z G_loc is checked against a fine quadrature
    const mixtureRheology rock = mixtureRheology::oneSpecies({0.005, 2500}, rockLaw);
    const concentrationProfile C = concentrationProfile::uniform(0);
    const concentrationProfile phi =
        concentrationProfile::table({0.0, 0.1}, {0.5, 0.6});
    columnSettings s;
    s.theta = 25*deg;
    s.H = 0.1;
    s.lambda = 0;
    s.nCells = 400;
    s.grading = columnSettings::meshGrading::surface;
    const columnResult r = inclinedColumn(rock, C, s, &phi).solve();
    ASSERT_EQ(r.status, columnStatus::flowing) << r.message;

    const double H = 0.1, rg = 2500*9.81*std::cos(s.theta), mu = std::tan(s.theta);
    auto P = [&](double z) { return rg*(0.5*(H - z) + 0.5*(H*H - z*z)); };
    for (Eigen::Index j = 0; j < r.z.size(); ++j)
    {
        EXPECT_NEAR(r.P(j), P(r.z(j)), 1e-10*P(0));
    }
    // G_loc = sqrt(P/rho) I0 (mu - mu1)/(mu d (mu2 - mu)): the velocity by
    // Simpson's rule on 2e5 intervals
    const double c =
        rockLaw.I0*(mu - rockLaw.mu1)/(mu*0.005*(rockLaw.mu2 - mu))/std::sqrt(2500.0);
    const int n = 200000;
    double sum = 0;
    for (int k = 0; k <= n; ++k)
    {
        const double z = H*k/n;
        const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        sum += w*std::sqrt(std::max(P(z), 0.0));
    }
    const double uSurface = mu*c*sum*H/(3*n);
    EXPECT_NEAR(r.u(s.nCells), uSurface, 2e-4*uSurface);
    // and lower than with phi = 0.6 everywhere (less weight above)
    const columnResult r6 = inclinedColumn(rock, C, s).solve();
    EXPECT_LT(r.u(s.nCells), r6.u(s.nCells));
}


TEST(solidFraction, stepConcentrationAndProfilePressureMatchesQuadrature)
{
    // Mixture with a C_i step and phi(z) with a kink: the lithostatic
    // pressure integrates phi rho exactly across both
    const creepCase c;
    const concentrationProfile phi =
        concentrationProfile::table({0.0, 0.03, 0.1}, {0.5, 0.58, 0.55});
    columnSettings s;
    s.theta = 16*deg;
    s.H = 0.1;
    s.nCells = 50;
    const columnResult r = inclinedColumn(c.mixture, c.C, s, &phi).solve();
    ASSERT_EQ(r.status, columnStatus::flowing) << r.message;
    const double gc = 9.81*std::cos(s.theta);
    for (Eigen::Index j = 0; j < r.z.size(); j += 5)
    {
        // midpoint rule on a fine grid, split at the kink and the step
        double sum = 0;
        const double ends[] = {0.03, 0.05, 0.1};
        double a = r.z(j);
        for (const double b : ends)
        {
            if (b <= a) continue;
            const int n = 20000;
            const double h = (b - a)/n;
            for (int k = 0; k < n; ++k)
            {
                const double z = a + (k + 0.5)*h;
                sum += phi.value(z)*c.mixture.density(c.C.value(z))*h;
            }
            a = b;
        }
        EXPECT_NEAR(r.P(j), gc*sum, 1e-8*gc*sum + 1e-9);
    }

    // phi <= 0 somewhere is rejected by name
    const concentrationProfile bad = concentrationProfile::table({0.0, 0.1}, {0.0, 0.6});
    try
    {
        inclinedColumn(c.mixture, c.C, s, &bad);
        FAIL() << "no error for phi = 0";
    }
    catch (const inputError& e)
    {
        EXPECT_EQ(e.key(), "solidFraction");
    }
}


// ----- Base condition of the fluidity (columnSettings::baseFluidity) -----

namespace
{

columnResult solveRockNgf(int N, columnSettings::baseFluidity base)
{
    return solveRock(N, columnSettings::meshGrading::uniform, 0.4, base);
}

// int_0^H (1/xi^2)(G - G_loc) dz by the trapezoid rule on the nodes; for
// the rock layer at 25 deg 1/xi^2 and d are uniform. Integrating
// (1/xi^2) G - G'' = (1/xi^2) G_loc over the layer gives G'(0) - G'(H),
// i.e. zero for zero gradient at both ends
double integratedSource(const columnResult& r, double& scale)
{
    const double k = inverseXiSquared(std::tan(25*deg), rockLaw.mu1, 0.4, 0.005);
    double sum = 0;
    scale = 0;
    for (Eigen::Index j = 0; j + 1 < r.z.size(); ++j)
    {
        auto f = [&](Eigen::Index i, double& gl)
        {
            gl = localFluidity(std::tan(25*deg), r.P(i), 2500, 0.005, rockLaw);
            return k*(r.G(i) - gl);
        };
        double gla, glb;
        const double fa = f(j, gla), fb = f(j + 1, glb);
        const double h = r.z(j+1) - r.z(j);
        sum += 0.5*(fa + fb)*h;
        scale += 0.5*k*(gla + glb)*h;
    }
    return sum;
}

} // End anonymous namespace


TEST(baseFluidity, zeroGradientBaseCarriesNoFluidityFlux)
{
    using B = columnSettings::baseFluidity;
    const columnResult zg = solveRockNgf(800, B::zeroGradient);
    const columnResult zero = solveRockNgf(800, B::zero);
    ASSERT_EQ(zg.status, columnStatus::flowing) << zg.message;
    double scale = 0;
    // Zero gradient at both ends: the source integrates to zero
    const double balanceZg = integratedSource(zg, scale);
    EXPECT_LT(std::abs(balanceZg), 1e-4*scale);
    // G(0) = 0 draws fluidity out through the base: -G'(0), not small
    const double balanceZero = integratedSource(zero, scale);
    EXPECT_LT(balanceZero, -1e-2*scale);
    // One-sided slope at the base vanishes with the mesh
    const double h = zg.z(1) - zg.z(0);
    EXPECT_LT(std::abs(zg.G(1) - zg.G(0))/h, 1e-2*zg.G(0)/h);
    EXPECT_GT(zg.G(0), 0);
}


TEST(baseFluidity, localBaseImposesTheLocalFluidityAndRaisesTheBasalShear)
{
    using B = columnSettings::baseFluidity;
    const columnResult loc = solveRockNgf(400, B::local);
    const columnResult zero = solveRockNgf(400, B::zero);
    const double Gloc0 = localFluidity(std::tan(25*deg), loc.P(0), 2500, 0.005, rockLaw);
    EXPECT_GT(Gloc0, 0);
    EXPECT_DOUBLE_EQ(loc.G(0), Gloc0);
    EXPECT_EQ(zero.G(0), 0);
    // More basal shear: faster everywhere above the base
    for (Eigen::Index j = 1; j < loc.z.size(); ++j)
    {
        EXPECT_GT(loc.u(j), zero.u(j)) << "z = " << loc.z(j);
        EXPECT_GE(loc.G(j), 0);
    }
}


TEST(baseFluidity, everyBaseConditionConvergesAtSecondOrder)
{
    using B = columnSettings::baseFluidity;
    for (B base : {B::zero, B::local, B::zeroGradient})
    {
        const int N0 = 100;
        columnResult r[4];
        for (int k = 0; k < 4; ++k)
        {
            r[k] = solveRockNgf(N0 << k, base);
            ASSERT_EQ(r[k].status, columnStatus::flowing);
        }
        const std::array<double, 2> orders = nestedOrders(r, N0);
        for (int k = 0; k < 2; ++k)
        {
            EXPECT_GE(orders[k], 1.8) << baseFluidityName(base) << " refinement " << k;
            EXPECT_LE(orders[k], 2.3) << baseFluidityName(base) << " refinement " << k;
        }
    }
}


TEST(baseFluidity, namesRoundTripAndAnUnknownNameIsRefusedByKey)
{
    using B = columnSettings::baseFluidity;
    for (B base : {B::zero, B::local, B::zeroGradient})
    {
        EXPECT_EQ(baseFluidityFromName(baseFluidityName(base)), base);
    }
    try
    {
        baseFluidityFromName("zeroGradeint", "ngfColumnDict.baseFluidity");
        FAIL() << "an unknown base condition was accepted";
    }
    catch (const inputError& e)
    {
        EXPECT_EQ(e.key(), "ngfColumnDict.baseFluidity");
        EXPECT_NE(std::string(e.what()).find("zeroGradeint"), std::string::npos);
    }
}


// ---------------------------------------------------------------- Richardson

namespace
{

// Max |u - u_ref| / u_ref(H) at the nodes of r; ref on a nested finer mesh
double maxErrorToNested(const columnResult& r, const columnResult& ref)
{
    const int N = int(r.z.size()) - 1;
    const int k = (int(ref.z.size()) - 1)/N;
    double e = 0;
    for (int j = 0; j <= N; ++j)
    {
        e = std::max(e, std::abs(r.u(j) - ref.u(k*j)));
    }
    return e/ref.u(ref.z.size() - 1);
}

} // End anonymous namespace


TEST(richardson, cancelsTheSecondOrderErrorOfTheBagnoldProfile)
{
    // Surface-graded mesh, local model: G_loc ~ sqrt(H - z) is linear in
    // the mesh coordinate s and dz/ds is linear, so the trapezoid rule's
    // error is exactly C h^2 (Euler-Maclaurin with a quadratic integrand):
    // the extrapolation removes it to round-off, where each solve alone
    // is second order
    const bagnoldProfile exact(rockLaw, 0.005, 0.1, 0.6, 9.81, 25*deg);
    const double us = exact.velocity(0.1);
    for (int N : {25, 100, 400})
    {
        const columnResult r = solveRock<richardsonColumn>(N, columnSettings::meshGrading::surface);
        ASSERT_EQ(r.status, columnStatus::flowing) << r.message;
        EXPECT_NE(r.message.find("Richardson extrapolation"), std::string::npos) << r.message;
        const double eR = maxAbsErrorToBagnold(r)/us;
        const double eN = maxAbsErrorToBagnold(solveRock(N, columnSettings::meshGrading::surface))/us;
        std::cout << "    Bagnold, N = " << N << ": error N " << eN << ", Richardson " << eR
            << std::endl;
        EXPECT_GT(eN, 1e-7) << N;
        EXPECT_LT(eR, 1e-12) << N;
    }
}


TEST(richardson, fourthOrderOnASmoothNonLocalProfile)
{
    // NGF, pure rock at 25 deg, surface-graded mesh: smooth G, no step.
    // Observed order of the extrapolated u from four nested N (differences
    // at common nodes), against the second order of the plain solves
    const int N0 = 25;
    columnResult rich[4], plain[4];
    for (int k = 0; k < 4; ++k)
    {
        rich[k] = solveRock<richardsonColumn>
        (
            N0 << k, columnSettings::meshGrading::surface, 0.4
        );
        plain[k] = solveRock(N0 << k, columnSettings::meshGrading::surface, 0.4);
        ASSERT_EQ(rich[k].status, columnStatus::flowing) << rich[k].message;
    }
    const std::array<double, 2> pR = nestedOrders(rich, N0);
    const std::array<double, 2> pN = nestedOrders(plain, N0);
    for (int k = 0; k < 2; ++k)
    {
        std::cout << "    NGF rock, refinement " << k << ": order plain " << pN[k]
            << ", Richardson " << pR[k] << std::endl;
        EXPECT_GE(pR[k], 3.5) << "refinement " << k;
        EXPECT_LE(pR[k], 4.5) << "refinement " << k;
        EXPECT_NEAR(pN[k], 2, 0.2) << "refinement " << k;
    }
}


TEST(richardson, nestedSolvesExtrapolateNodeByNode)
{
    // The combination itself: (4 f_2N - f_N)/3 at the common nodes, the
    // exact node quantities (z, C_i, P, mu1bar) of the N solve
    const creepCase c;
    const columnResult a = c.solve(40, 0.4), b = c.solve(80, 0.4);
    columnResult r;
    const int guarded = richardsonExtrapolate(a, b, r);
    ASSERT_EQ(r.z.size(), 41);
    for (int j = 0; j <= 40; ++j)
    {
        EXPECT_EQ(r.z(j), a.z(j));
        EXPECT_DOUBLE_EQ(r.z(j), b.z(2*j));
        EXPECT_EQ(r.P(j), a.P(j));
        const double uR = (4*b.u(2*j) - a.u(j))/3;
        if (uR*b.u(2*j) >= 0)
        {
            EXPECT_DOUBLE_EQ(r.u(j), uR);
        }
        else
        {
            EXPECT_EQ(r.u(j), b.u(2*j));
        }
    }
    EXPECT_GE(guarded, 0);
    // Meshes that are not nested (N and 3N) are refused
    const columnResult d = c.solve(120, 0.4);
    EXPECT_THROW(richardsonExtrapolate(a, d, r), std::invalid_argument);
}


TEST(richardson, sharpConcentrationStepDoesNoHarm)
{
    // The segregated creeping layer (C_i step 0.3 -> 0.95): NGF smooths
    // G across the step, but mu1bar jumps there and the creeping base is
    // exponentially slow. Against the 12800-cell solve: with the step on a
    // node (z = 0.05) the extrapolation of N and 2N is no worse than the
    // plain 2N solve; with the step between nodes (z = 0.0513) the error
    // is no clean power of h and the extrapolation gains nothing over its
    // own 2N solve (measured: 1.2-2x the 2N error), but it stays better
    // than the plain solve on the same N mesh
    for (double zStep : {0.05, 0.0513})
    {
        const creepCase c0;
        const mixtureRheology& mix = c0.mixture;
        const concentrationProfile C = concentrationProfile::step(zStep, 0.3, 0.95);
        columnSettings s;
        s.theta = 16*deg;
        s.H = 0.1;
        s.lambda = 0.4;
        s.nCells = 12800;
        const columnResult ref = inclinedColumn(mix, C, s).solve();
        ASSERT_EQ(ref.status, columnStatus::flowing) << ref.message;
        for (int N : {50, 100, 200, 400})
        {
            s.nCells = N;
            const columnResult rich = richardsonColumn(mix, C, s).solve();
            const columnResult plain = inclinedColumn(mix, C, s).solve();
            s.nCells = 2*N;
            const columnResult fine = inclinedColumn(mix, C, s).solve();
            const double eR = maxErrorToNested(rich, ref);
            const double eN = maxErrorToNested(plain, ref);
            const double eF = maxErrorToNested(fine, ref);
            std::cout << "    step at " << zStep << ", N = " << N << ": error N " << eN
                << ", 2N " << eF << ", Richardson " << eR << std::endl;
            if (zStep == 0.05)
            {
                EXPECT_LE(eR, eF) << "step on a node, N = " << N;
            }
            EXPECT_LT(eR, eN) << "step at " << zStep << ", N = " << N;
            // and it stays a velocity profile: non-negative, monotone
            for (int j = 1; j <= N; ++j)
            {
                EXPECT_GE(rich.u(j), rich.u(j-1)) << "N = " << N << " node " << j;
            }
        }
    }
}


TEST(richardson, staticLayerStaysStatic)
{
    const creepCase c;
    columnSettings s;
    s.theta = std::atan(0.14);
    s.H = 0.1;
    s.lambda = 0.4;
    s.nCells = 50;
    const columnResult r = richardsonColumn(c.mixture, c.C, s).solve();
    EXPECT_EQ(r.status, columnStatus::staticLayer);
    EXPECT_EQ(r.u.size(), 51);
    EXPECT_EQ(r.u.cwiseAbs().maxCoeff(), 0);
}

/*---------------------------------------------------------------------------*\
  rockIceFoam: unit and verification tests of the segregation closures
  (segregationVelocity) and the transient segregating column
  (segregatingColumn) of granularCore
\*---------------------------------------------------------------------------*/

#include "segregatingColumn.H"
#include "inputError.H"
#include "inputErrorKey.H"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>

using namespace granularCore;
using rockIceTest::keyOf;

namespace
{

const muILaw rockLaw{0.38, 0.74, 0.412};
const muILaw iceLaw{0.144, 0.44, 0.147};

const double dSmall = 0.005;

species rockOf(double R) { return {R >= 1 ? R*dSmall : dSmall, 2500}; }
species iceOf(double R) { return {R >= 1 ? dSmall : dSmall/R, 1000}; }

mixtureRheology makeMixture(double R)
{
    // rock-ice contacts as smooth as ice-ice (the paper's mu_ri = mu_ii)
    return mixtureRheology(rockOf(R), iceOf(R), rockLaw, iceLaw, iceLaw);
}

} // End anonymous namespace


// ---------------------------------------------------------------------------
// Closures
// ---------------------------------------------------------------------------

TEST(segregationClosure, noSizeOrDensityDifferenceNoFlux)
{
    segregationClosure c;
    c.kappa = 0.5;
    const species a{0.006, 1800};
    for (double C : {0.0, 0.1, 0.5, 0.9, 1.0})
    {
        for (double gd : {0.0, 1.0, 37.0})
        {
            EXPECT_EQ(c.iceFlux(a, a, C, gd), 0.0);
            EXPECT_EQ(c.iceVelocity(a, a, C, gd), 0.0);
        }
    }
    // Diffusion still mixes
    EXPECT_GT(c.diffusivity(a, a, 0.5, 10), 0);
}


TEST(segregationClosure, fluxVanishesAtPureSpeciesAndZeroShear)
{
    const segregationClosure c;
    for (double R : {0.5, 1.0, 2.0})
    {
        EXPECT_EQ(c.iceFlux(rockOf(R), iceOf(R), 0, 10), 0.0);
        EXPECT_EQ(c.iceFlux(rockOf(R), iceOf(R), 1, 10), 0.0);
        EXPECT_EQ(c.iceFlux(rockOf(R), iceOf(R), 0.4, 0), 0.0);
    }
}


TEST(segregationClosure, lightOrLargeIceRisesForRUpToOne)
{
    // R <= 1: ice is lighter and at least as large: both mechanisms push
    // it up, at every concentration and for any kappa and friction factor
    for (double R : {0.5, 0.7, 1.0})
    {
        for (double kappa : {-0.9, 0.0, 0.9})
        {
            for (double f : {0.0, 0.3, 1.0})
            {
                for (double kRho : {-0.9, 0.0, 0.9})
                {
                    segregationClosure c;
                    c.kappa = kappa;
                    c.kappaRho = kRho;
                    c.frictionFactor = f;
                    for (double C = 0.05; C < 1; C += 0.05)
                    {
                        EXPECT_GT(c.iceFlux(rockOf(R), iceOf(R), C, 5), 0)
                            << "R " << R << " kappa " << kappa
                            << " kappaRho " << kRho << " C " << C;
                    }
                }
            }
        }
    }
}


TEST(segregationClosure, densityOnlyMatchesLinearModel)
{
    // Equal sizes: F = C_D d ln(rho_r/rho_i) gammaDot C (1 - C)
    const segregationClosure c;
    const species r{0.005, 2500}, i{0.005, 1000};
    const double C = 0.3, gd = 12;
    EXPECT_NEAR
    (
        c.iceFlux(r, i, C, gd),
        0.081*0.005*std::log(2.5)*gd*C*(1 - C),
        1e-15
    );
}


TEST(segregationClosure, kappaRhoZeroIsTheLinearDensityTerm)
{
    // kappaRho = 0 (the default) gives the closure written out term by
    // term (linear density term, size term with kappa and f_mu), for both
    // orderings of the sizes
    for (double R : {0.5, 1.0, 2.0})
    {
        segregationClosure c;
        c.kappa = 0.6;
        c.frictionFactor = 0.4;
        ASSERT_EQ(c.kappaRho, 0.0);
        const species r = rockOf(R), i = iceOf(R);
        for (double C : {0.1, 0.3, 0.5, 0.9})
        {
            const double dbar = C*i.d + (1 - C)*r.d;
            const double Srho = c.CD*dbar*std::log(r.rho/i.rho);
            const double CL = R < 1 ? C : 1 - C;
            const double sigma = R < 1 ? 1 : (R > 1 ? -1 : 0);
            const double Sd = R == 1 ? 0 :
                c.frictionFactor*c.CS*dSmall*std::abs(std::log(R))
               *(1 + c.kappa*(2*CL - 1));
            EXPECT_NEAR(c.length(r, i, C), Srho + sigma*Sd, 1e-15)
                << "R " << R << " C " << C;
        }
    }
}


TEST(segregationClosure, kappaRhoScalesTheDensityTermByConcentration)
{
    // Equal sizes: F = C_D d ln(rho_r/rho_i) (1 + kappaRho (C_i - C_r))
    // gammaDot C (1 - C); kappaRho > 0 slows scarce light ice
    segregationClosure c;
    c.kappaRho = 0.7;
    const species r{0.005, 2500}, i{0.005, 1000};
    const double gd = 12;
    for (double C : {0.1, 0.5, 0.8})
    {
        EXPECT_NEAR
        (
            c.iceFlux(r, i, C, gd),
            0.081*0.005*std::log(2.5)*(1 + 0.7*(2*C - 1))*gd*C*(1 - C),
            1e-15
        );
    }
    // heavier ice sinks, its factor is that of the light rock
    const species heavy{0.005, 4000};
    EXPECT_NEAR
    (
        c.length(r, heavy, 0.2),
        0.081*0.005*std::log(2500.0/4000.0)*(1 + 0.7*(0.8 - 0.2)),
        1e-15
    );
}


TEST(segregationClosure, kappaRhoTurnsRTwoDownwardWhereIceIsScarce)
{
    // R = 2 with kappa = 0: a density term weakened where ice is scarce
    // (kappaRho > 0) against the size term makes ice sink at C_i = 0.2 and
    // rise at 0.5 (the direction of Cui et al. Fig. 3b), without the size
    // asymmetry kappa
    const double R = 2;
    segregationClosure c;
    c.kappaRho = 0.8;
    // f_mu so that S_rho/S_d = 1.2 at C_i = 0.5 (where the factor is 1)
    const double dbar = 0.5*(rockOf(R).d + iceOf(R).d);
    c.frictionFactor = c.CD*dbar*std::log(2.5)/(1.2*c.CS*dSmall*std::log(R));
    ASSERT_LE(c.frictionFactor, 1);
    EXPECT_LT(c.iceFlux(rockOf(R), iceOf(R), 0.2, 5), 0);
    EXPECT_GT(c.iceFlux(rockOf(R), iceOf(R), 0.5, 5), 0);
    c.kappaRho = 0;
    EXPECT_GT(c.iceFlux(rockOf(R), iceOf(R), 0.2, 5), 0);
}


TEST(segregationClosure, sizeOnlyMatchesLinearModel)
{
    // Equal densities, ice large (R = 0.5): w_l = 0.26 d_s ln(d_l/d_s)
    // gammaDot (1 - c_l) (Schlick et al. 2015)
    const segregationClosure c;
    const species r{0.005, 2500}, i{0.01, 2500};
    const double C = 0.6, gd = 3;
    EXPECT_NEAR
    (
        c.iceVelocity(r, i, C, gd),
        0.26*0.005*std::log(2.0)*gd*(1 - C),
        1e-15
    );
}


TEST(segregationClosure, competitionForRAboveOneChangesSignWithConcentration)
{
    // R = 2: small light ice, large heavy rock. With the size term
    // strongest where ice (small) is scarce (kappa > 0) and comparable in
    // size to the density term, ice sinks at C_i = 0.2 and rises at 0.5, as
    // in Cui et al. Fig. 3b / Duan et al. 2021.
    const double R = 2;
    segregationClosure c;
    c.kappa = 0.8;
    // density term over the size term at C_i = 0.5, where (1 + kappa
    // (C_L - C_S)) = 1: choose f_mu so that S_rho/S_d = 1.2 there
    const double dbar = 0.5*(rockOf(R).d + iceOf(R).d);
    const double Srho = c.CD*dbar*std::log(2.5);
    c.frictionFactor = Srho/(1.2*c.CS*dSmall*std::log(R));
    ASSERT_LE(c.frictionFactor, 1);

    EXPECT_LT(c.iceFlux(rockOf(R), iceOf(R), 0.2, 5), 0);
    EXPECT_GT(c.iceFlux(rockOf(R), iceOf(R), 0.5, 5), 0);

    // exactly one change of sign in (0, 1)
    int changes = 0;
    double prev = c.length(rockOf(R), iceOf(R), 0.001);
    for (double C = 0.002; C < 1; C += 0.001)
    {
        const double s = c.length(rockOf(R), iceOf(R), C);
        changes += (s > 0) != (prev > 0);
        prev = s;
    }
    EXPECT_EQ(changes, 1);

    // Without the asymmetry the direction is the opposite: the density
    // term scales with the mixture diameter dbar, largest where the large
    // rock dominates, so ice would rise at C_i = 0.2, against the DEM
    c.kappa = 0;
    EXPECT_GT(c.iceFlux(rockOf(R), iceOf(R), 0.2, 5), 0);
    EXPECT_LT(c.iceFlux(rockOf(R), iceOf(R), 0.95, 5), 0);
}


TEST(segregationClosure, antisymmetricUnderSpeciesSwap)
{
    // The flux of rock computed by swapping the labels is minus that of ice
    for (double R : {0.5, 0.7, 1.0, 2.0})
    {
        segregationClosure c;
        c.kappa = 0.6;
        c.kappaRho = -0.3;
        c.frictionFactor = 0.4;
        for (double C : {0.1, 0.35, 0.5, 0.8})
        {
            const double Fi = c.iceFlux(rockOf(R), iceOf(R), C, 7);
            const double Fr = c.iceFlux(iceOf(R), rockOf(R), 1 - C, 7);
            EXPECT_NEAR(Fr, -Fi, 1e-15*std::abs(Fi) + 1e-300)
                << "R " << R << " C " << C;
        }
    }
}


TEST(segregationClosure, diffusivityIsAGammaDotDbarSquared)
{
    const segregationClosure c;
    const species r{0.01, 2500}, i{0.005, 1000};
    EXPECT_NEAR(c.diffusivity(r, i, 0.5, 4), 0.042*4*0.0075*0.0075, 1e-18);
    EXPECT_EQ(c.diffusivity(r, i, 0.5, 0), 0.0);
}


TEST(segregationClosure, badInputNamesTheKey)
{
    auto bad = [](auto modify)
    {
        segregationClosure c;
        modify(c);
        return keyOf([&] { c.validate(); });
    };
    EXPECT_EQ(bad([](segregationClosure& c) { c.CS = -1; }), "segregation.CS");
    EXPECT_EQ(bad([](segregationClosure& c) { c.CD = NAN; }), "segregation.CD");
    EXPECT_EQ(bad([](segregationClosure& c) { c.A = -0.1; }), "segregation.A");
    EXPECT_EQ(bad([](segregationClosure& c) { c.kappa = 1; }), "segregation.kappa");
    EXPECT_EQ(bad([](segregationClosure& c) { c.kappaRho = -1; }), "segregation.kappaRho");
    EXPECT_EQ(bad([](segregationClosure& c) { c.kappaRho = NAN; }), "segregation.kappaRho");
    EXPECT_EQ(bad([](segregationClosure& c) { c.frictionFactor = 1.5; }),
        "segregation.frictionFactor");
    EXPECT_EQ(bad([](segregationClosure&) {}), "<no error>");
}


TEST(segregationClosure, fluctuationMobilityIsTheFormulaAtAPoint)
{
    // m = gammaDot + beta sqrt(gammaDot sqrt(P/rho)/d)
    segregationClosure c;
    const double gd = 4, P = 1000, rho = 1900, d = 0.006;
    EXPECT_EQ(c.rate(gd, P, rho, d), gd);       // shearRate: the shear rate
    c.mobility = segregationClosure::mobilityModel::fluctuation;
    EXPECT_EQ(c.rate(gd, P, rho, d), gd);       // beta 0: the shear rate
    c.beta = 0.7;
    const double m = gd + 0.7*std::sqrt(gd*std::sqrt(P/rho)/d);
    EXPECT_NEAR(c.rate(gd, P, rho, d), m, 1e-14*m);
    // = gammaDot (1 + beta I^-1/2), I = gammaDot d/sqrt(P/rho)
    const double I = gd*d/std::sqrt(P/rho);
    EXPECT_NEAR(c.rate(gd, P, rho, d), gd*(1 + 0.7/std::sqrt(I)), 1e-13*m);
    EXPECT_EQ(c.rate(0, P, rho, d), 0.0);       // no shear, no mobility
    EXPECT_EQ(c.rate(gd, 0, rho, d), gd);       // no pressure: the shear rate
    // the flux and the diffusivity take the mobility in place of gammaDot
    const species r = rockOf(2), i = iceOf(2);
    EXPECT_NEAR(c.iceFlux(r, i, 0.3, m), m*0.3*0.7*c.length(r, i, 0.3), 1e-18);
    EXPECT_GT(m/gd, 2.0);   // a creeping layer (small I) gains most
}


TEST(segregationClosure, contactRatioScalesTheDensityTermByFrictionRatio)
{
    // R = 1: the density term alone; contactRatio multiplies it by
    // frictionRatio^nRho
    segregationClosure c;
    const species r = rockOf(1), i = iceOf(1);
    const double S0 = c.length(r, i, 0.4);
    c.frictionRatio = 0.5;
    EXPECT_EQ(c.length(r, i, 0.4), S0);     // densityFriction none
    c.densityFriction = segregationClosure::densityFrictionModel::contactRatio;
    c.nRho = 2;
    EXPECT_NEAR(c.length(r, i, 0.4), 0.25*S0, 1e-15*S0);
    c.nRho = 0;
    EXPECT_NEAR(c.length(r, i, 0.4), S0, 1e-15*S0);

    // The ratio of a mixture: mu1 of ice-ice over mu1 of rock-ice
    const muILaw rough{0.245, 0.60, 0.3};
    const mixtureRheology m(r, i, rockLaw, iceLaw, rough);
    EXPECT_NEAR(segregationClosure::contactFrictionRatio(m), 0.144/0.245, 1e-15);
    EXPECT_EQ(segregationClosure::contactFrictionRatio(makeMixture(1)), 1.0);
}


TEST(segregationClosure, newKeywordsBadInputNamesTheKey)
{
    auto bad = [](auto modify)
    {
        segregationClosure c;
        modify(c);
        return keyOf([&] { c.validate(); });
    };
    EXPECT_EQ(bad([](segregationClosure& c) { c.beta = -0.1; }), "segregation.beta");
    EXPECT_EQ(bad([](segregationClosure& c) { c.beta = NAN; }), "segregation.beta");
    EXPECT_EQ(bad([](segregationClosure& c) { c.nRho = -1; }), "segregation.nRho");
    EXPECT_EQ(bad([](segregationClosure& c) { c.frictionRatio = 0; }),
        "segregation.frictionRatio");
}


// ---------------------------------------------------------------------------
// Segregating column
// ---------------------------------------------------------------------------

namespace
{

columnSettings columnOf(double thetaDeg, double H, int N)
{
    columnSettings s;
    s.theta = thetaDeg*M_PI/180;
    s.H = H;
    s.nCells = N;
    return s;
}


//- Gray & Chugunov (2006) steady balance with constant coefficients,
//  q C (1 - C) = D dC/dz, zero net flux: C = 1/(1 + exp(-Pe (z/H - zeta0))),
//  Pe = q H/D, zeta0 from the mean Cbar:
//  exp(-Pe zeta0) = (exp(Pe Cbar) - 1)/(exp(Pe) - exp(Pe Cbar))
double grayChugunov(double zeta, double Pe, double Cbar)
{
    const double a = std::exp(Pe*Cbar);
    const double x = (a - 1)/(std::exp(Pe) - a);
    const double zeta0 = -std::log(x)/Pe;
    return 1/(1 + std::exp(-Pe*(zeta - zeta0)));
}


//- Cell average of the analytic profile (Simpson on the cell)
double cellAverage(double z0, double z1, double H, double Pe, double Cbar)
{
    const int n = 8;
    double s = 0;
    for (int k = 0; k <= 2*n; ++k)
    {
        const double z = z0 + (z1 - z0)*k/(2*n);
        const double w = (k == 0 || k == 2*n) ? 1 : (k % 2 ? 4 : 2);
        s += w*grayChugunov(z/H, Pe, Cbar);
    }
    return s/(6*n);
}

} // End anonymous namespace


TEST(segregatingColumn, conservesIceToRoundOffAndStaysBounded)
{
    // R = 0.7, the paper's creeping case, NGF shear re-solved every step,
    // from an uneven start
    const mixtureRheology m = makeMixture(0.7);
    segregationSettings s;
    s.endTime = 5;
    s.maxDeltaT = 0.05;
    const segregatingColumn col(m, columnOf(20, 0.1, 100), segregationClosure{}, s);
    Eigen::VectorXd C0(100);
    for (int j = 0; j < 100; ++j)
    {
        C0(j) = 0.5 + 0.4*std::sin(0.3*j);
    }
    const segregationResult r = col.run(C0);
    ASSERT_EQ(r.status, columnStatus::flowing) << r.message;
    EXPECT_GT(r.steps, 50);
    EXPECT_NEAR(r.Ci.sum(), C0.sum(), 1e-12*C0.sum());
    EXPECT_GE(r.Ci.minCoeff(), -1e-14);
    EXPECT_LE(r.Ci.maxCoeff(), 1 + 1e-14);
}


//- A sharp start (all ice on top) at the largest Courant number: C_i must
//  stay in [0, 1] and the ice volume (25 cells) be kept
static void fullSegregationStaysBounded(segregationSettings::fluxScheme scheme)
{
    const mixtureRheology m = makeMixture(0.5);
    segregationSettings s;
    s.endTime = 3;
    s.cfl = 1;
    s.scheme = scheme;
    const segregatingColumn col(m, columnOf(20, 0.1, 50), segregationClosure{}, s);
    Eigen::VectorXd C0 = Eigen::VectorXd::Zero(50);
    C0.tail(25).setOnes();
    const segregationResult r = col.run(C0);
    EXPECT_GE(r.Ci.minCoeff(), -1e-14);
    EXPECT_LE(r.Ci.maxCoeff(), 1 + 1e-14);
    EXPECT_NEAR(r.Ci.sum(), 25, 1e-11);
}


TEST(segregatingColumn, staysBoundedAtFullSegregation)
{
    fullSegregationStaysBounded(segregationSettings::fluxScheme::upwind);
}


TEST(segregatingColumn, vanLeerStaysBoundedAtFullSegregation)
{
    fullSegregationStaysBounded(segregationSettings::fluxScheme::vanLeer);
}


//- Max-norm errors of the steady profile against Gray & Chugunov (2006) on
//  N = 20, 40, 80, 160 cells: equal sizes, density only, uniform shear, so
//  q = gammaDot C_D d ln 2.5 and D = A gammaDot d^2 are constant and the
//  steady state is the logistic profile
static std::vector<double> grayChugunovErrors(segregationSettings::fluxScheme scheme, double& Pe)
{
    const species r{0.005, 2500}, i{0.005, 1000};
    const mixtureRheology m(r, i, rockLaw, iceLaw, iceLaw);
    const segregationClosure c;
    const double gd = 10, H = 0.02, Cbar = 0.4;
    const double q = gd*c.CD*0.005*std::log(2.5);
    const double D = c.A*gd*0.005*0.005;
    Pe = q*H/D;

    std::vector<double> err;
    for (int N : {20, 40, 80, 160})
    {
        segregationSettings s;
        s.shear = segregationSettings::shearModel::uniform;
        s.gammaDot = gd;
        s.endTime = 40*H*H/D;          // many diffusion times: steady
        s.maxDeltaT = 1e9;
        s.writeInterval = s.endTime;
        s.scheme = scheme;
        const segregatingColumn col(m, columnOf(20, H, N), c, s);
        const segregationResult res = col.run(Cbar);
        double e = 0;
        for (int j = 0; j < N; ++j)
        {
            const double exact = cellAverage(j*H/N, (j + 1)*H/N, H, Pe, Cbar);
            e = std::max(e, std::abs(res.Ci(j) - exact));
        }
        err.push_back(e);
        EXPECT_NEAR(res.Ci.mean(), Cbar, 1e-12);
        EXPECT_GE(res.Ci.minCoeff(), 0);
        EXPECT_LE(res.Ci.maxCoeff(), 1);
    }
    return err;
}


TEST(segregatingColumn, grayChugunovSteadyProfileFirstOrder)
{
    // The upwinded segregation flux makes the scheme first order
    double Pe = 0;
    const std::vector<double> err =
        grayChugunovErrors(segregationSettings::fluxScheme::upwind, Pe);
    ASSERT_GT(Pe, 5);
    const double p1 = std::log2(err[0]/err[1]);
    const double p2 = std::log2(err[1]/err[2]);
    EXPECT_LT(err[2], 0.02);
    EXPECT_GT(p1, 0.85);
    EXPECT_GT(p2, 0.85);
    RecordProperty("errN80", std::to_string(err[2]));
    std::printf
    (
        "Gray-Chugunov Pe = %.2f, upwind: max error %.3e %.3e %.3e %.3e,"
        " orders %.2f %.2f %.2f\n",
        Pe, err[0], err[1], err[2], err[3], p1, p2, std::log2(err[2]/err[3])
    );
}


TEST(segregatingColumn, grayChugunovSteadyProfileVanLeerSecondOrder)
{
    // MUSCL / van Leer reconstruction of the two cell values of the flux:
    // second order where the profile is smooth (the limiter clips at the
    // extrema of C only, here the walls, where it is first order), and
    // below the upwind error on every mesh
    double Pe = 0;
    const std::vector<double> up =
        grayChugunovErrors(segregationSettings::fluxScheme::upwind, Pe);
    const std::vector<double> err =
        grayChugunovErrors(segregationSettings::fluxScheme::vanLeer, Pe);
    const double p2 = std::log2(err[1]/err[2]);
    const double p3 = std::log2(err[2]/err[3]);
    for (std::size_t k = 0; k < err.size(); ++k)
    {
        EXPECT_LT(err[k], up[k]);
    }
    EXPECT_GT(p2, 1.6);
    EXPECT_GT(p3, 1.6);
    std::printf
    (
        "Gray-Chugunov Pe = %.2f, vanLeer: max error %.3e %.3e %.3e %.3e,"
        " orders %.2f %.2f %.2f\n",
        Pe, err[0], err[1], err[2], err[3], std::log2(err[0]/err[1]), p2, p3
    );
}


TEST(segregatingColumn, wellMixedStartSegregatesAndSharpensVelocity)
{
    // R = 1 (density only), C_i = 0.5, 20 deg: ice rises; the ice-rich top
    // flows faster than the well-mixed layer did
    const mixtureRheology m = makeMixture(1);
    segregationSettings s;
    s.endTime = 60;
    s.maxDeltaT = 0.05;
    s.writeInterval = 1;
    const columnSettings cs = columnOf(20, 0.1, 80);
    const segregatingColumn col(m, cs, segregationClosure{}, s);
    const segregationResult r = col.run(0.5);
    ASSERT_EQ(r.status, columnStatus::flowing) << r.message;
    ASSERT_GT(r.series.size(), 10u);
    EXPECT_NEAR(r.series.front().dComOverFin, 0, 1e-12);
    EXPECT_GT(r.series.back().dComOverFin, 0.5);
    EXPECT_GT(r.Ci.tail(5).mean(), 0.9);
    EXPECT_LT(r.Ci.head(5).mean(), 0.2);

    // The velocity profile sharpens: against the well-mixed column, the
    // rock-rich lower half (below the rocks' stopping angle) slows down and
    // the shear concentrates in the ice-rich top
    const concentrationProfile mixed = concentrationProfile::uniform(0.5);
    const inclinedColumn c0(m, mixed, cs);
    const columnResult r0 = c0.solve();
    ASSERT_EQ(r0.status, columnStatus::flowing);
    const int N = cs.nCells;
    const double ratioSeg = r.column.u(N/2)/r.column.u(N);
    const double ratioMixed = r0.u(N/2)/r0.u(N);
    EXPECT_LT(ratioSeg, 0.5*ratioMixed);
    std::printf
    (
        "R = 1: dCOM/dCOM_fin %.3f at t = %g s; u(H/2)/u(H) %.3f (mixed %.3f)\n",
        r.series.back().dComOverFin, r.series.back().t, ratioSeg, ratioMixed
    );
}


TEST(segregatingColumn, fluctuationMobilitySegregatesACreepingLayerFaster)
{
    // R = 0.5 (large light ice), 18 deg, NGF: the base turns rock-rich and
    // hardly shears.
    // beta 0 is the shear-rate closure to the bit; beta > 0 segregates more
    // in the same time
    const mixtureRheology m = makeMixture(0.5);
    segregationSettings s;
    s.endTime = 20;
    s.maxDeltaT = 0.05;
    s.writeInterval = 1;
    columnSettings cs = columnOf(18, 0.1, 40);
    cs.lambda = 0.4;
    segregationClosure c;
    const segregationResult r0 = segregatingColumn(m, cs, c, s).run(0.5);
    c.mobility = segregationClosure::mobilityModel::fluctuation;
    const segregationResult r1 = segregatingColumn(m, cs, c, s).run(0.5);
    c.beta = 0.5;
    const segregationResult r2 = segregatingColumn(m, cs, c, s).run(0.5);
    ASSERT_EQ(r0.status, columnStatus::flowing) << r0.message;
    ASSERT_EQ(r2.status, columnStatus::flowing) << r2.message;
    EXPECT_EQ((r1.Ci - r0.Ci).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_GT(r2.series.back().dComOverFin, r0.series.back().dComOverFin + 0.05);
    EXPECT_NEAR(r2.Ci.mean(), 0.5, 1e-12);      // still conservative
    std::printf
    (
        "R = 0.5, 18 deg, 20 s: dCOM/dCOM_fin %.3f (shearRate), %.3f (fluctuation, beta 0.5)\n",
        r0.series.back().dComOverFin, r2.series.back().dComOverFin
    );
}


TEST(segregatingColumn, badSettingsNameTheKey)
{
    const mixtureRheology m = makeMixture(1);
    auto bad = [&](auto modify)
    {
        segregationSettings s;
        s.endTime = 1;
        modify(s);
        return keyOf([&]
        {
            segregatingColumn(m, columnOf(20, 0.1, 10), segregationClosure{}, s);
        });
    };
    EXPECT_EQ(bad([](segregationSettings& s) { s.endTime = 0; }), "segregation.endTime");
    EXPECT_EQ(bad([](segregationSettings& s) { s.cfl = 1.5; }), "segregation.cfl");
    EXPECT_EQ(bad([](segregationSettings& s) { s.shearInterval = 0; }),
        "segregation.shearInterval");
    EXPECT_EQ(bad([](segregationSettings& s) { s.maxDeltaT = -1; }), "segregation.maxDeltaT");
    EXPECT_EQ(bad([](segregationSettings&) {}), "<no error>");

    segregationSettings s;
    s.endTime = 1;
    const segregatingColumn col(m, columnOf(20, 0.1, 10), segregationClosure{}, s);
    Eigen::VectorXd C0 = Eigen::VectorXd::Constant(10, 0.5);
    C0(3) = 1.2;
    EXPECT_EQ(keyOf([&] { col.run(C0); }), "segregation.initial");
    EXPECT_EQ(keyOf([&] { col.run(Eigen::VectorXd::Constant(4, 0.5)); }),
        "segregation.initial");
}

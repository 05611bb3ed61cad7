/*---------------------------------------------------------------------------*\
  rockIceFoam: unit tests of granularCore's pointwise physics
  (Cui et al. Eqs. 1-5, 8, 9; README.md, "The physics in five lines")
\*---------------------------------------------------------------------------*/

#include "mixtureRheology.H"
#include "fluidity.H"
#include "granularViscosity.H"
#include "inputError.H"
#include "inputErrorKey.H"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>

using namespace granularCore;
using rockIceTest::keyOf;

namespace
{

// Rock-ice materials of the paper: rock-rock friction 0.6, ice-ice and
// rock-ice 0.01 (gravity-driven fits of Table 1)
const muILaw rockLaw{0.38, 0.74, 0.412};
const muILaw iceLaw{0.144, 0.44, 0.147};
const muILaw rockIceLaw{0.245, 0.60, 0.3};   // a distinct third law

mixtureRheology makeMixture(double R)
{
    // small diameter 5 mm; the larger species grows with R = d_r/d_i
    const double dSmall = 0.005;
    const double dr = R >= 1 ? R*dSmall : dSmall;
    const double di = R >= 1 ? dSmall : dSmall/R;
    return mixtureRheology({dr, 2500}, {di, 1000}, rockLaw, iceLaw, rockIceLaw);
}

void expectLawEq(const muILaw& a, const muILaw& b)
{
    EXPECT_DOUBLE_EQ(a.mu1, b.mu1);
    EXPECT_DOUBLE_EQ(a.mu2, b.mu2);
    EXPECT_DOUBLE_EQ(a.I0, b.I0);
}

} // End anonymous namespace


TEST(contactProbability, equalSizesGiveConcentration)
{
    for (double Ci : {0.0, 0.1, 0.37, 0.5, 0.8, 1.0})
    {
        const contactProbability p = contactProbability::compute(Ci, 0.005, 0.005);
        EXPECT_NEAR(p.pi, Ci, 1e-15);
        EXPECT_NEAR(p.pr, 1 - Ci, 1e-15);
        EXPECT_NEAR(p.pii, Ci*Ci, 1e-15);
        EXPECT_NEAR(p.pri, 2*Ci*(1 - Ci), 1e-15);
    }
}


TEST(contactProbability, matchesNumberRatioFormOfEqs4And5)
{
    // Eqs. 4-5 written out with the large (L) and small (S) species
    for (double R : {0.5, 0.7, 1.5, 2.0})
    {
        const mixtureRheology m = makeMixture(R);
        for (double Ci : {0.2, 0.5, 0.8})
        {
            const bool rockLarge = R >= 1;
            const double CL = rockLarge ? 1 - Ci : Ci;
            const double CS = 1 - CL;
            const double dL = rockLarge ? m.rock().d : m.ice().d;
            const double dS = rockLarge ? m.ice().d : m.rock().d;
            const double nLoverS = (CL/CS)*std::pow(dS/dL, 3);
            const double pL = nLoverS*dL/(nLoverS*dL + dS);
            const double pIce = rockLarge ? 1 - pL : pL;

            const contactProbability p = m.probabilities(Ci);
            EXPECT_NEAR(p.pi, pIce, 1e-14) << "R = " << R << " Ci = " << Ci;
            EXPECT_NEAR(p.pii + p.prr + p.pri, 1, 1e-15);
            EXPECT_GE(p.pri, 0);
        }
    }
}


TEST(contactProbability, largerSpeciesHasFewerContacts)
{
    // At equal volume fractions the larger species has fewer particles, so
    // fewer contacts: p_rock < 1/2 for R > 1 and > 1/2 for R < 1
    EXPECT_LT(makeMixture(2).probabilities(0.5).pr, 0.5);
    EXPECT_GT(makeMixture(0.5).probabilities(0.5).pr, 0.5);
}


TEST(mixtureRheology, concentrationEdgesGiveSinglePhaseLawsExactly)
{
    for (double R : {0.5, 1.0, 2.0})
    {
        const mixtureRheology m = makeMixture(R);
        expectLawEq(m.law(0), rockLaw);
        expectLawEq(m.law(1), iceLaw);
        EXPECT_DOUBLE_EQ(m.diameter(0), m.rock().d);
        EXPECT_DOUBLE_EQ(m.diameter(1), m.ice().d);
        EXPECT_DOUBLE_EQ(m.density(0), 2500);
        EXPECT_DOUBLE_EQ(m.density(1), 1000);
    }
}


TEST(mixtureRheology, symmetricUnderSwappingSpecies)
{
    const mixtureRheology a = makeMixture(2);
    // The same grains with the roles of "rock" and "ice" exchanged
    const mixtureRheology b
    (
        a.ice(), a.rock(), a.iceIce(), a.rockRock(), a.rockIce()
    );
    for (double Ci : {0.0, 0.15, 0.5, 0.9, 1.0})
    {
        const muILaw la = a.law(Ci), lb = b.law(1 - Ci);
        EXPECT_NEAR(la.mu1, lb.mu1, 1e-15);
        EXPECT_NEAR(la.mu2, lb.mu2, 1e-15);
        EXPECT_NEAR(la.I0, lb.I0, 1e-15);
        EXPECT_NEAR(a.diameter(Ci), b.diameter(1 - Ci), 1e-18);
        EXPECT_NEAR(a.density(Ci), b.density(1 - Ci), 1e-12);
        EXPECT_NEAR(a.probabilities(Ci).prr, b.probabilities(1 - Ci).pii, 1e-15);
    }
}


TEST(mixtureRheology, mixtureLawLiesBetweenItsParts)
{
    // Eq. 2 is a convex combination: mu1bar within [min, max] of the three
    const mixtureRheology m = makeMixture(0.7);
    for (double Ci = 0; Ci <= 1.0; Ci += 0.05)
    {
        const double mu1 = m.law(Ci).mu1;
        EXPECT_GE(mu1, iceLaw.mu1 - 1e-15);
        EXPECT_LE(mu1, rockLaw.mu1 + 1e-15);
    }
}


TEST(muILaw, inverseRoundTrip)
{
    for (const muILaw& law : {rockLaw, iceLaw, rockIceLaw})
    {
        for (double t = 0.01; t < 1; t += 0.07)
        {
            const double mu = law.mu1 + t*(law.mu2 - law.mu1);
            EXPECT_NEAR(law.mu(law.inertialNumber(mu)), mu, 1e-14);
        }
        for (double I : {1e-6, 1e-3, 0.05, 0.3, 2.0})
        {
            EXPECT_NEAR(law.inertialNumber(law.mu(I)), I, 1e-10*std::max(1.0, I));
        }
        EXPECT_EQ(law.inertialNumber(law.mu1), 0);
        EXPECT_TRUE(std::isinf(law.inertialNumber(law.mu2)));
        EXPECT_DOUBLE_EQ(law.mu(0), law.mu1);
    }
}


TEST(fluidity, localFluidityVanishesAtOrBelowYield)
{
    const mixtureRheology m = makeMixture(0.7);
    for (double Ci : {0.0, 0.3, 1.0})
    {
        const muILaw law = m.law(Ci);
        for (double mu : {0.0, 0.5*law.mu1, law.mu1})
        {
            EXPECT_EQ(localFluidity(mu, 100, 2000, 0.005, law), 0);
        }
        EXPECT_GT(localFluidity(law.mu1 + 1e-3, 100, 2000, 0.005, law), 0);
    }
}


TEST(fluidity, localFluidityIsShearRateOverMu)
{
    // Eq. 8 equals gammaDot_loc/mu with I(mu) from Eq. 1
    const muILaw law = rockLaw;
    const double mu = 0.5, P = 350, rho = 2500, d = 0.005;
    const double I = law.inertialNumber(mu);
    const double gammaDot = I*std::sqrt(P/rho)/d;
    EXPECT_NEAR(localFluidity(mu, P, rho, d, law), gammaDot/mu, 1e-12*gammaDot);
    EXPECT_TRUE(std::isinf(localFluidity(law.mu2, P, rho, d, law)));
    EXPECT_EQ(localFluidity(mu, 0, rho, d, law), 0);
}


TEST(fluidity, inverseXiSquaredIsBoundedAtYield)
{
    EXPECT_EQ(inverseXiSquared(0.38, 0.38, 0.4, 0.005), 0);
    const double k = inverseXiSquared(0.40, 0.38, 0.4, 0.005);
    const double xi = 0.4*0.005/std::sqrt(0.02);   // Eq. 9
    EXPECT_NEAR(k, 1/(xi*xi), 1e-9/(xi*xi));
}


TEST(table1, rowsOfThePaper)
{
    // Cui et al., Table 1, transcribed here independently of muILaw.C
    struct row { const char* type; double muCon, mu1, mu2, I0; };
    const row rows[] =
    {
        {"gravityDriven", 0.01, 0.144, 0.44, 0.147},
        {"gravityDriven", 0.05, 0.21, 0.548, 0.289},
        {"gravityDriven", 0.1, 0.245, 0.60, 0.3},
        {"gravityDriven", 0.6, 0.38, 0.74, 0.412},
        {"planarShear", 0.01, 0.16, 0.478, 0.127},
        {"planarShear", 0.05, 0.21, 0.548, 0.289},
        {"planarShear", 0.1, 0.261, 0.672, 0.412},
        {"planarShear", 0.6, 0.38, 0.74, 0.427}
    };
    for (const row& r : rows)
    {
        const muILaw law = table1(r.type, r.muCon);
        EXPECT_DOUBLE_EQ(law.mu1, r.mu1) << r.type << " " << r.muCon;
        EXPECT_DOUBLE_EQ(law.mu2, r.mu2) << r.type << " " << r.muCon;
        EXPECT_DOUBLE_EQ(law.I0, r.I0) << r.type << " " << r.muCon;
        EXPECT_NO_THROW(law.validate("table1"));
    }
    EXPECT_EQ(keyOf([]{ table1("gravityDriven", 0.3); }), "muCon");
    EXPECT_EQ(keyOf([]{ table1("rotatingDrum", 0.6); }), "flowType");
}


TEST(validation, errorsNameTheRejectedInput)
{
    const species rock{0.005, 2500}, ice{0.005, 1000};
    EXPECT_EQ
    (
        keyOf([&]{ mixtureRheology(rock, ice, {0.5, 0.4, 0.3}, iceLaw, iceLaw); }),
        "muI.rockRock.mu2"
    );
    EXPECT_EQ
    (
        keyOf([&]{ mixtureRheology(rock, ice, rockLaw, {0.1, 0.4, -0.1}, iceLaw); }),
        "muI.iceIce.I0"
    );
    EXPECT_EQ
    (
        keyOf([&]{ mixtureRheology(rock, ice, rockLaw, iceLaw, {0.2, 0.2, 0.1}); }),
        "muI.rockIce.mu2"
    );
    EXPECT_EQ
    (
        keyOf([&]{ mixtureRheology({-0.005, 2500}, ice, rockLaw, iceLaw, iceLaw); }),
        "species.rock.d"
    );
    EXPECT_EQ
    (
        keyOf([&]{ mixtureRheology(rock, {0.005, 0}, rockLaw, iceLaw, iceLaw); }),
        "species.ice.rho"
    );
    EXPECT_EQ
    (
        keyOf([&]{ mixtureRheology::oneSpecies({0.005, NAN}, rockLaw, "species.rock"); }),
        "species.rock.rho"
    );
    EXPECT_EQ(keyOf([]{ mixtureRheology::validateConcentration(1.2); }), "Ci");
    EXPECT_EQ(keyOf([]{ mixtureRheology::validateConcentration(-1e-9); }), "Ci");
    EXPECT_EQ(keyOf([]{ mixtureRheology::validateConcentration(0.5); }), "<no error>");

    // The message says what was wrong, not only where
    try
    {
        muILaw{0.5, 0.4, 0.3}.validate("muI.rockRock");
        FAIL() << "mu1 >= mu2 accepted";
    }
    catch (const inputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("greater than mu1"), std::string::npos);
    }
}


TEST(bagnoldProfile, matchesItsDefinition)
{
    const bagnoldProfile b(rockLaw, 0.005, 0.1, 0.6, 9.81, 25*M_PI/180);
    EXPECT_NEAR(b.inertialNumber, rockLaw.inertialNumber(std::tan(25*M_PI/180)), 1e-15);
    EXPECT_EQ(b.velocity(0), 0);
    // du/dz = gammaDot (central difference)
    const double z = 0.05, h = 1e-6;
    EXPECT_NEAR
    (
        (b.velocity(z + h) - b.velocity(z - h))/(2*h), b.shearRate(z),
        1e-6*b.shearRate(z)
    );
}


// Viscous forms used by the OpenFOAM viscosity models (granularViscosity.H)

TEST(granularViscosity, localViscosityGivesMuIStress)
{
    // tau = eta gammaDot = mu(I) P with I = gammaDot d sqrt(rho/P)
    const regularisation reg;
    const double P = 800, rho = 2500, d = 0.005;
    for (double gammaDot : {1e-3, 0.5, 20.0, 400.0})
    {
        const double eta = localViscosity(gammaDot, P, rho, d, rockLaw, reg);
        const double I = gammaDot*d*std::sqrt(rho/P);
        EXPECT_DOUBLE_EQ(inertialNumber(gammaDot, P, rho, d), I);
        EXPECT_NEAR(stressRatio(eta, gammaDot, P), rockLaw.mu(I), 1e-14);
    }
}


TEST(granularViscosity, regularisationKeepsTheLawFinite)
{
    const regularisation reg{2.0, 1e-5, 1e-3};
    const double rho = 1000, d = 0.005;
    // P <= 0 and gammaDot = 0: evaluated at pMin and gammaDotMin
    const double eta0 = localViscosity(0, -5, rho, d, iceLaw, reg);
    EXPECT_DOUBLE_EQ(eta0, localViscosity(1e-5, 2.0, rho, d, iceLaw, reg));
    EXPECT_TRUE(std::isfinite(eta0));
    EXPECT_DOUBLE_EQ(reg.pressure(-1), 2.0);
    EXPECT_DOUBLE_EQ(reg.pressure(std::nan("")), 2.0);
    EXPECT_DOUBLE_EQ(reg.shearRate(3.0), 3.0);
    EXPECT_DOUBLE_EQ(reg.friction(0.9, iceLaw), iceLaw.mu2 - 1e-3);
    EXPECT_DOUBLE_EQ(reg.friction(-0.1, iceLaw), 0);
    EXPECT_DOUBLE_EQ(reg.friction(0.2, iceLaw), 0.2);
    // and G_loc stays finite at the regularised friction
    EXPECT_TRUE(std::isfinite(localFluidity(reg.friction(1.0, iceLaw), 100, rho, d, iceLaw)));
}


TEST(granularViscosity, fluidityViscosityIsTheLocalLawAtGLoc)
{
    // eta = P/G with G = G_loc(mu): the stress ratio of that viscous state
    // at gammaDot = gammaDot_loc(mu) is mu again (Eqs. 6 and 8)
    const double P = 500, rho = 2500, d = 0.005;
    for (double mu : {0.4, 0.5, 0.7})
    {
        const double G = localFluidity(mu, P, rho, d, rockLaw);
        const double gammaDot = localShearRate(mu, P, rho, d, rockLaw);
        const double eta = fluidityViscosity(P, G);
        EXPECT_NEAR(stressRatio(eta, gammaDot, P), mu, 1e-13);
    }
    EXPECT_TRUE(std::isinf(fluidityViscosity(P, 0)));
    EXPECT_TRUE(std::isinf(fluidityViscosity(P, 1e-310)));   // no overflow trap
}


TEST(granularViscosity, localFluidityMuDerivativeMatchesFiniteDifference)
{
    const double P = 300, rho = 1000, d = 0.0071;
    const muILaw law = iceLaw;
    for (double t : {1e-3, 0.1, 0.5, 0.9, 0.99})
    {
        const double mu = law.mu1 + t*(law.mu2 - law.mu1);
        const double h = 1e-7*mu;
        const double fd =
            (localFluidity(mu + h, P, rho, d, law) - localFluidity(mu - h, P, rho, d, law))
           /(2*h);
        const double exact = localFluidityMuDerivative(mu, P, rho, d, law);
        EXPECT_NEAR(exact, mu*fd, 1e-5*std::abs(exact)) << "mu = " << mu;
    }
    EXPECT_EQ(localFluidityMuDerivative(law.mu1, P, rho, d, law), 0);
    EXPECT_TRUE(std::isinf(localFluidityMuDerivative(law.mu2, P, rho, d, law)));
    // finite just above yield: K/(mu2 - mu1)
    const double K = law.I0*std::sqrt(P/rho)/d;
    EXPECT_NEAR
    (
        localFluidityMuDerivative(law.mu1*(1 + 1e-12), P, rho, d, law),
        K/(law.mu2 - law.mu1), 1e-6*K
    );
}


TEST(fluidity, sharedBranchesGiveTheClosedFormsBitwise)
{
    // G_loc, gammaDot_loc and mu dG_loc/dmu share one implementation of the
    // branches of Eq. 8 (localBranches); each must equal, to the last bit,
    // its closed form written out here with its own branches
    const double inf = std::numeric_limits<double>::infinity();
    for (const muILaw& law : {rockLaw, iceLaw, rockIceLaw})
    {
        for (double P : {-5.0, 0.0, 1e-3, 1.0, 345.6, 2e5})
        {
            for (double rho : {1000.0, 2500.0})
            {
                for (int k = -3; k <= 23; ++k)
                {
                    const double mu = law.mu1 + k*(law.mu2 - law.mu1)/20;
                    const double d = 0.0043;
                    const double v = std::sqrt((P > 0 ? P : 0)/rho);
                    const double I = law.I0*(mu - law.mu1)/(law.mu2 - mu);
                    const double K = law.I0*v/d, a = law.mu2 - mu;
                    const bool flowing = mu > law.mu1 && mu < law.mu2;
                    const double gd = mu <= law.mu1 ? 0 : (flowing ? I*v/d : inf);
                    const double G = mu <= law.mu1 ? 0 : (flowing ? I*v/d/mu : inf);
                    const double dG = mu <= law.mu1 ? 0
                      : (flowing
                         ? K/a - K*(mu - law.mu1)/(mu*a) + K*(mu - law.mu1)/(a*a)
                         : inf);
                    EXPECT_EQ(localShearRate(mu, P, rho, d, law), gd) << "mu " << mu << " P " << P;
                    EXPECT_EQ(localFluidity(mu, P, rho, d, law), G) << "mu " << mu << " P " << P;
                    EXPECT_EQ(localFluidityMuDerivative(mu, P, rho, d, law), dG)
                        << "mu " << mu << " P " << P;
                }
            }
        }
    }
    // a level bed (mu = 0 <= mu1) gives 0, not 0/0
    EXPECT_EQ(localFluidity(0, 100, 2500, 0.005, rockLaw), 0);
}


TEST(granularViscosity, regularisationValidationNamesTheKey)
{
    auto keyOf = [](const regularisation& r) -> std::string
    {
        try { r.validate("regularisation"); }
        catch (const inputError& e) { return e.key(); }
        return "<no error>";
    };
    EXPECT_EQ(keyOf(regularisation{0, 1e-6, 1e-3}), "regularisation.pMin");
    EXPECT_EQ(keyOf(regularisation{1, -1, 1e-3}), "regularisation.gammaDotMin");
    EXPECT_EQ(keyOf(regularisation{1, 1e-6, 0}), "regularisation.muEpsilon");
    EXPECT_EQ(keyOf(regularisation{}), "<no error>");
}

#include "inclinedColumn.H"
#include "fluidity.H"
#include "inputError.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace granularCore
{

void columnSettings::validate() const
{
    const double pi = 3.14159265358979323846;
    requireFinite("theta", theta);
    if (!(theta > 0 && theta < 0.5*pi))
    {
        throw inputError
        (
            "theta",
            "must be in (0, 90) degrees, got " + std::to_string(theta*180/pi)
        );
    }
    requirePositive("H", H);
    requirePositive("phi", phi);
    requireInRange("phi", phi, 0, 1);
    requirePositive("g", g);
    requireFinite("lambda", lambda);
    if (lambda < 0)
    {
        throw inputError("lambda", "must be >= 0, got " + std::to_string(lambda));
    }
    if (nCells < 2 || nCells > 100000000)
    {
        throw inputError
        (
            "nCells",
            "must be in [2, 1e8], got " + std::to_string(nCells)
        );
    }
}


namespace
{

//- solveTridiagonalTwisted on arrays of n: sub-, main and super-diagonal,
//  right-hand side, two scratch arrays and the solution x
void twistedSolve
(
    const Eigen::Index n,
    const double* lo,
    const double* di,
    const double* up,
    const double* rh,
    double* cp,
    double* dp,
    double* xp
)
{
    auto x = [xp](Eigen::Index i) -> double& { return xp[i]; };

    if (n < 3)
    {
        // Forward elimination and back substitution
        const double r0 = 1/di[0];
        cp[0] = n > 1 ? up[0]*r0 : 0;
        dp[0] = rh[0]*r0;
        for (Eigen::Index i = 1; i < n; ++i)
        {
            const double r = 1/(di[i] - lo[i]*cp[i-1]);
            cp[i] = 0;
            dp[i] = (rh[i] - lo[i]*dp[i-1])*r;
        }
        x(n-1) = dp[n-1];
        for (Eigen::Index i = n - 2; i >= 0; --i)
        {
            x(i) = dp[i] - cp[i]*x(i+1);
        }
        return;
    }

    // Twisted factorisation: elimination from both ends at once (two
    // independent recurrences, one division per row each) towards the
    // middle row m, then substitution from m outwards. Below m,
    // x_i = d_i - c_i x_{i+1}; above m, x_i = d_i - c_i x_{i-1}.
    const Eigen::Index m = n/2;
    {
        const double rt = 1/di[0];
        cp[0] = up[0]*rt;
        dp[0] = rh[0]*rt;
        const double rb = 1/di[n-1];
        cp[n-1] = lo[n-1]*rb;
        dp[n-1] = rh[n-1]*rb;
    }
    const Eigen::Index top = m;             // rows 0 .. m-1
    const Eigen::Index bottom = n - 1 - m;  // rows m+1 .. n-1
    for (Eigen::Index k = 1; k < bottom; ++k)
    {
        const Eigen::Index i = k, j = n - 1 - k;
        const double rt = 1/(di[i] - lo[i]*cp[i-1]);
        const double rb = 1/(di[j] - up[j]*cp[j+1]);
        cp[i] = up[i]*rt;
        dp[i] = (rh[i] - lo[i]*dp[i-1])*rt;
        cp[j] = lo[j]*rb;
        dp[j] = (rh[j] - up[j]*dp[j+1])*rb;
    }
    if (top > bottom)
    {
        const Eigen::Index i = top - 1;
        const double rt = 1/(di[i] - lo[i]*cp[i-1]);
        cp[i] = up[i]*rt;
        dp[i] = (rh[i] - lo[i]*dp[i-1])*rt;
    }

    // The middle row, with its neighbours eliminated
    x(m) =
        (rh[m] - lo[m]*dp[m-1] - up[m]*dp[m+1])
       /(di[m] - lo[m]*cp[m-1] - up[m]*cp[m+1]);

    // Substitution outwards
    for (Eigen::Index k = 1; k <= bottom; ++k)
    {
        const Eigen::Index i = m - k, j = m + k;
        x(i) = dp[i] - cp[i]*x(i+1);
        x(j) = dp[j] - cp[j]*x(j-1);
    }
    if (top > bottom)
    {
        x(0) = dp[0] - cp[0]*x(1);
    }
}

} // End anonymous namespace


void solveTridiagonal(tridiagonalSystem& s, Eigen::Ref<Eigen::VectorXd> x)
{
    const Eigen::Index n = s.diag.size();
    Eigen::VectorXd& c = s.scratchC;
    Eigen::VectorXd& d = s.scratchD;
    c.resize(n);
    d.resize(n);

    // Forward elimination
    c(0) = n > 1 ? s.upper(0)/s.diag(0) : 0;
    d(0) = s.rhs(0)/s.diag(0);
    for (Eigen::Index i = 1; i < n; ++i)
    {
        const double m = s.diag(i) - s.lower(i)*c(i-1);
        c(i) = i + 1 < n ? s.upper(i)/m : 0;
        d(i) = (s.rhs(i) - s.lower(i)*d(i-1))/m;
    }

    // Back substitution
    x(n-1) = d(n-1);
    for (Eigen::Index i = n - 2; i >= 0; --i)
    {
        x(i) = d(i) - c(i)*x(i+1);
    }
}


void solveTridiagonalTwisted
(
    tridiagonalSystem& s,
    Eigen::Ref<Eigen::VectorXd> x
)
{
    const Eigen::Index n = s.diag.size();
    s.scratchC.resize(n);
    s.scratchD.resize(n);
    twistedSolve
    (
        n, s.lower.data(), s.diag.data(), s.upper.data(), s.rhs.data(),
        s.scratchC.data(), s.scratchD.data(), x.data()
    );
}


inclinedColumn::inclinedColumn
(
    const mixtureRheology& mixture,
    const concentrationProfile& concentration,
    const columnSettings& settings,
    const concentrationProfile* solidFraction
)
:
    mixture_(mixture),
    concentration_(concentration),
    solidFraction_(solidFraction),
    settings_((settings.validate(), settings)),
    mu_(std::tan(settings_.theta)),
    pg_
    (
        (solidFraction ? 1 : settings_.phi)
       *settings_.g*std::cos(settings_.theta)
    ),
    steps_(concentration.breakpoints(0, settings_.H))
{
    if (solidFraction_)
    {
        const double lo = solidFraction_->minValue(0, settings_.H);
        if (!(lo > 0))
        {
            throw inputError
            (
                "solidFraction",
                "must be > 0 through the layer, got a minimum of "
              + std::to_string(lo)
            );
        }
    }
    tabulate();
}


int inclinedColumn::materialOf(double Ci)
{
    // The last few entries cover uniform and step profiles, whose few
    // values recur from node to piece
    const int n = int(materials_.size());
    for (int m = n - 1; m >= 0 && m >= n - 4; --m)
    {
        if (materials_[m].Ci == Ci)
        {
            return m;
        }
    }
    materials_.push_back
    (
        {Ci, mixture_.diameter(Ci), mixture_.density(Ci), mixture_.law(Ci)}
    );
    return n;
}


void inclinedColumn::tabulate()
{
    const int N = settings_.nCells;
    const double H = settings_.H;
    const bool lithostatic =
        settings_.pressure == columnSettings::pressureModel::lithostatic;
    const double inf = std::numeric_limits<double>::infinity();

    materials_.clear();
    nodes(z_);

    // W = P/pg of a point of grain density rho (the pressure model without
    // its slope factor, >= 0)
    auto pointW = [&](double z, double rho)
    {
        const double W =
            lithostatic
          ? weight(z, H)
          : solidFraction(z)*rho*(H - z);
        return W > 0 ? W : 0;
    };

    // Nodes, from the free surface down so that the lithostatic W
    // accumulates cell by cell; C_i from above, except at the surface
    nodeMat_.resize(N + 1);
    nodeW_.resize(N + 1);
    nodeSqrtW_.resize(N + 1);
    nodeIScale_.resize(N + 1);
    minMu1_ = inf;
    minMu2_ = inf;
    for (int j = N; j >= 0; --j)
    {
        const double zj = z_(j);
        const double Ci =
            j < N
          ? concentration_.valueAbove(zj)
          : concentration_.valueBelow(H);
        const int mi = materialOf(Ci);
        const material& m = materials_[mi];
        nodeMat_[j] = mi;
        double W =
            lithostatic
          ? (j == N ? 0 : nodeW_(j+1) + weight(zj, z_(j+1)))
          : solidFraction(zj)*m.rho*(H - zj);
        W = W > 0 ? W : 0;
        nodeW_(j) = W;
        nodeSqrtW_(j) = std::sqrt(W);

        // I = gammaDot d sqrt(rho/P); at the free surface (P = 0) at the
        // centre of the top half-cell
        if (j == N)
        {
            W = pointW(H - 0.25*(H - z_(N-1)), m.rho);
        }
        nodeIScale_(j) = W > 0 ? m.d*std::sqrt(m.rho/W) : 0;

        minMu1_ = std::min(minMu1_, m.law.mu1);
        minMu2_ = std::min(minMu2_, m.law.mu2);
    }

    // Both sides of every step inside the layer
    stepMu2_.clear();
    for (const double zb : steps_)
    {
        for
        (
            const double Ci :
            {concentration_.valueBelow(zb), concentration_.valueAbove(zb)}
        )
        {
            const muILaw law = mixture_.law(Ci);
            minMu1_ = std::min(minMu1_, law.mu1);
            minMu2_ = std::min(minMu2_, law.mu2);
            stepMu2_.emplace_back(zb, law.mu2);
        }
    }

    nodeCi_.resize(N + 1);
    nodeMu1_.resize(N + 1);
    nodeMu2_.resize(N + 1);
    for (int j = 0; j <= N; ++j)
    {
        const material& m = materials_[nodeMat_[j]];
        nodeCi_(j) = m.Ci;
        nodeMu1_(j) = m.law.mu1;
        nodeMu2_(j) = m.law.mu2;
    }

    pieces_.clear();
    uPoints_.clear();
    uEnd_.clear();
    invH_.resize(N);
    for (int j = 0; j < N; ++j)
    {
        invH_(j) = 1/(z_(j+1) - z_(j));
    }

    if (settings_.lambda > 0)
    {
        pieces_.reserve(N + 1 + 2*steps_.size());

        // Pieces of the NGF dual cells. Unknowns: nodes 1..N (G(0)
        // imposed) or 0..N (zero gradient at the base: node 0 carries its
        // half cell). Marching down from the free surface, the lithostatic
        // W accumulates piece by piece: W(p) = W(q) + int_p^q rho.
        const int o =
            settings_.base == columnSettings::baseFluidity::zeroGradient
          ? 1 : 0;
        const std::vector<double>& steps = steps_;
        std::ptrdiff_t ib = std::ptrdiff_t(steps.size()) - 1;
        double Wq = 0;
        double q = H;

        // The pieces of [lo, q] for unknown i (i < 0: the base node, whose
        // G(0) is imposed: only W accumulates). On a piece C_i is taken at
        // the midpoint and G_loc ~ sqrt(W) is integrated exactly for a
        // linear W: the mean of sqrt(W) over [p, q] is
        // (2/3)(a^2 + ab + b^2)/(a + b) with a = sqrt(W(p)), b = sqrt(W(q)).
        auto addHalfCell = [&](double lo, int i)
        {
            while (q > lo)
            {
                while (ib >= 0 && steps[ib] >= q)
                {
                    --ib;
                }
                const double p = (ib >= 0 && steps[ib] > lo) ? steps[ib] : lo;
                const int mi = materialOf(concentration_.value(0.5*(p + q)));
                const double rho = materials_[mi].rho;

                double Wp;
                if (lithostatic)
                {
                    Wp = Wq + weight(p, q);
                }
                else
                {
                    Wp = solidFraction(p)*rho*(H - p);
                    Wq = solidFraction(q)*rho*(H - q);
                }
                const double a = std::sqrt(Wp > 0 ? Wp : 0);
                const double b = std::sqrt(Wq > 0 ? Wq : 0);
                const double meanSqrtW =
                    a + b > 0 ? (2.0/3.0)*(a*a + a*b + b*b)/(a + b) : 0;
                if (i >= 0)
                {
                    // A unknown's pieces come one after the other: merge
                    // those of one material
                    if
                    (
                        !pieces_.empty() && pieces_.back().unknown == i
                     && pieces_.back().mat == mi
                    )
                    {
                        pieces_.back().len += q - p;
                        pieces_.back().lenSqrtW += meanSqrtW*(q - p);
                    }
                    else
                    {
                        pieces_.push_back({i, mi, q - p, meanSqrtW*(q - p)});
                    }
                }
                q = p;
                Wq = Wp;
            }
        };

        // The flux terms: node j+1 is unknown j + o; node 0 is unknown 0
        // (zero gradient: no flux through z = 0) or carries the imposed
        // G(0) (its flux term goes to the right-hand side in assemble).
        // Free surface: zero gradient, no flux through z = H.
        const int Nu = N + o;
        fluxLower_.setZero(Nu);
        fluxDiag_.setZero(Nu);
        fluxUpper_.setZero(Nu);
        for (int j = N - 1; j >= 0; --j)
        {
            const double m = 0.5*(z_(j) + z_(j+1));
            addHalfCell(m, j + o);
            addHalfCell(z_(j), j - 1 + o);

            const int a = j - 1 + o, b = j + o;
            const double invH = invH_(j);
            fluxDiag_(b) += invH;
            if (a >= 0)
            {
                fluxDiag_(a) += invH;
                fluxUpper_(a) = -invH;
                fluxLower_(b) = -invH;
            }
        }
    }
    else
    {
        // Local model: the trapezoids of u, with one-sided values at each
        // step inside a cell; the points come in pairs (the ends of one
        // trapezoid)
        auto add = [&](double z, double Ci)
        {
            const int mi = materialOf(Ci);
            uPoints_.push_back
            (
                {z, std::sqrt(pointW(z, materials_[mi].rho)), mi}
            );
        };
        uPoints_.reserve(2*N + 2*steps_.size());
        uEnd_.reserve(N);
        for (int j = 0; j < N; ++j)
        {
            const double a = z_(j), b = z_(j+1);
            add(a, concentration_.valueAbove(a));
            for (const double zb : concentration_.breakpoints(a, b))
            {
                add(zb, concentration_.valueBelow(zb));
                add(zb, concentration_.valueAbove(zb));
            }
            add(b, concentration_.valueBelow(b));
            uEnd_.push_back(int(uPoints_.size()));
        }
    }
}


double inclinedColumn::weight(double a, double b) const
{
    const double rhoR = mixture_.rock().rho;
    const double rhoI = mixture_.ice().rho;
    if (!solidFraction_)
    {
        // rho = rho_r + (rho_i - rho_r) C_i, integrated exactly over [a, b]
        return rhoR*(b - a) + (rhoI - rhoR)*concentration_.integral(a, b);
    }

    // phi rho with both profiles piecewise linear: on each piece between
    // the breakpoints of either the product is quadratic, which Simpson's
    // rule integrates exactly (one-sided values at the piece ends)
    std::vector<double> ends = concentration_.breakpoints(a, b);
    const std::vector<double> phiEnds = solidFraction_->breakpoints(a, b);
    ends.insert(ends.end(), phiEnds.begin(), phiEnds.end());
    ends.push_back(b);
    std::sort(ends.begin(), ends.end());

    auto phiRho = [&](double phi, double Ci)
    {
        return phi*(rhoR + (rhoI - rhoR)*Ci);
    };
    double sum = 0, p = a;
    for (const double q : ends)
    {
        if (q > p)
        {
            const double m = 0.5*(p + q);
            sum += (q - p)/6*
            (
                phiRho
                (
                    solidFraction_->valueAbove(p), concentration_.valueAbove(p)
                )
              + 4*phiRho(solidFraction_->value(m), concentration_.value(m))
              + phiRho
                (
                    solidFraction_->valueBelow(q), concentration_.valueBelow(q)
                )
            );
            p = q;
        }
    }
    return sum;
}


double inclinedColumn::pressure(double z, double rho, double pg) const
{
    const double P =
        settings_.pressure == columnSettings::pressureModel::lithostatic
      ? pg*weight(z, settings_.H)
      : pg*solidFraction(z)*rho*(settings_.H - z);
    return P > 0 ? P : 0;    // round-off at the free surface
}


inclinedColumn::pointState inclinedColumn::at
(
    double z,
    double Ci,
    double pg
) const
{
    pointState s;
    s.Ci = Ci;
    s.d = mixture_.diameter(Ci);
    s.rho = mixture_.density(Ci);
    s.law = mixture_.law(Ci);
    s.P = pressure(z, s.rho, pg);
    return s;
}


void inclinedColumn::nodes(Eigen::VectorXd& z) const
{
    const int N = settings_.nCells;
    const double H = settings_.H;
    z.resize(N + 1);
    for (int j = 0; j <= N; ++j)
    {
        const double s = double(j)/N;
        z(j) =
            settings_.grading == columnSettings::meshGrading::surface
          ? H*(1 - (1 - s)*(1 - s))
          : H*s;
    }
    z(N) = H;
}


const char* baseFluidityName(columnSettings::baseFluidity b)
{
    switch (b)
    {
        case columnSettings::baseFluidity::zero: return "zero";
        case columnSettings::baseFluidity::local: return "local";
        case columnSettings::baseFluidity::zeroGradient: return "zeroGradient";
    }
    return "?";
}


columnSettings::baseFluidity baseFluidityFromName
(
    const std::string& name,
    const std::string& key
)
{
    for
    (
        auto b :
        {
            columnSettings::baseFluidity::zero,
            columnSettings::baseFluidity::local,
            columnSettings::baseFluidity::zeroGradient
        }
    )
    {
        if (name == baseFluidityName(b))
        {
            return b;
        }
    }
    throw inputError
    (
        key,
        "unknown base condition '" + name
      + "' (valid: zero, local, zeroGradient)"
    );
}


double inclinedColumn::baseLocalFluidity() const
{
    return baseLocalFluidity(mu_, pg_);
}


double inclinedColumn::baseLocalFluidity(double mu, double pg) const
{
    const pointState s = at(0, concentration_.valueAbove(0), pg);
    return localFluidity(mu, s.P, s.rho, s.d, s.law);
}


void inclinedColumn::assemble(tridiagonalSystem& sys, double G0) const
{
    Eigen::VectorXd k, kf;
    assemble(sys, G0, k, kf, mu_, pg_, settings_.lambda);
    sys.lower = fluxLower_;
    sys.upper = fluxUpper_;
}


void inclinedColumn::assemble
(
    tridiagonalSystem& sys,
    double G0,
    Eigen::VectorXd& k,
    Eigen::VectorXd& kf,
    double mu,
    double pg,
    double lambda
) const
{
    const int o =
        settings_.base == columnSettings::baseFluidity::zeroGradient ? 1 : 0;

    // Per C_i value: 1/xi^2 (Eq. 9) and (1/xi^2) G_loc/sqrt(W) (Eq. 8)
    const double sqrtPg = std::sqrt(pg);
    const Eigen::Index nMat = Eigen::Index(materials_.size());
    k.resize(nMat);
    kf.resize(nMat);
    for (Eigen::Index m = 0; m < nMat; ++m)
    {
        const material& mat = materials_[m];
        k(m) = inverseXiSquared(mu, mat.law.mu1, lambda, mat.d);
        kf(m) = k(m)*localFluidity(mu, 1, mat.rho, mat.d, mat.law)*sqrtPg;
    }

    // The flux terms' diagonal, then int (1/xi^2) and int (1/xi^2) G_loc
    // over the dual cells (the off-diagonals are the fixed flux terms)
    sys.diag = fluxDiag_;
    sys.rhs.setZero(fluxDiag_.size());
    double* diag = sys.diag.data();
    double* rhs = sys.rhs.data();
    for (const piece& pc : pieces_)
    {
        diag[pc.unknown] += k(pc.mat)*pc.len;
        rhs[pc.unknown] += kf(pc.mat)*pc.lenSqrtW;
    }
    if (!o)
    {
        // Dirichlet base: the known G0 moves to the right-hand side
        rhs[0] += invH_(0)*G0;
    }
}


void inclinedColumn::solve(columnResult& r) const
{
    solveWith(r, mu_, pg_, settings_.lambda);
}


void inclinedColumn::solve
(
    columnResult& r,
    double theta,
    double lambda
) const
{
    columnSettings s = settings_;
    s.theta = theta;
    s.lambda = lambda;
    s.validate();
    if ((lambda > 0) != (settings_.lambda > 0))
    {
        throw inputError
        (
            "lambda",
            "must be > 0 on a column set up with lambda > 0 and 0 on one set"
            " up with 0 (the local and the NGF model have other tables), got "
          + std::to_string(lambda)
        );
    }
    // mu and pg as in the constructor
    solveWith
    (
        r,
        std::tan(theta),
        (solidFraction_ ? 1 : settings_.phi)*settings_.g*std::cos(theta),
        lambda
    );
}


void inclinedColumn::solveWith
(
    columnResult& r,
    double mu,
    double pg,
    double lambda
) const
{
    const int N = settings_.nCells;
    const double H = settings_.H;

    // Node values from the tables
    r.z = z_;
    r.Ci = nodeCi_;
    r.mu1 = nodeMu1_;
    r.mu2 = nodeMu2_;
    r.P = pg*nodeW_;
    r.status = columnStatus::flowing;
    r.zNoSteadyState = 0;
    const auto zeroProfile = [&r, N]()
    {
        r.G.setZero(N + 1);
        r.gammaDot.setZero(N + 1);
        r.I.setZero(N + 1);
        r.u.setZero(N + 1);
    };

    std::ostringstream msg;
    if (mu >= minMu2_)
    {
        // The lowest height where mu >= mu2bar: a node or a step side
        double zAccel = H;
        for (int j = 0; j <= N; ++j)
        {
            if (mu >= r.mu2(j))
            {
                zAccel = r.z(j);
                break;
            }
        }
        for (const auto& zm : stepMu2_)
        {
            if (mu >= zm.second && zm.first < zAccel)
            {
                zAccel = zm.first;
            }
        }
        zeroProfile();
        r.status = columnStatus::noSteadyState;
        r.zNoSteadyState = zAccel;
        msg << "no steady state: tan(theta) = " << mu
            << " >= mu2bar at z = " << zAccel << " m (z/H = " << zAccel/H
            << "); the layer accelerates";
        r.message = msg.str();
        return;
    }
    if (!(mu > minMu1_))
    {
        zeroProfile();
        r.status = columnStatus::staticLayer;
        msg << "static layer: tan(theta) = " << mu
            << " <= mu1bar everywhere; the steady profile is zero";
        r.message = msg.str();
        return;
    }

    r.G.resize(N + 1);
    r.gammaDot.resize(N + 1);
    r.I.resize(N + 1);
    r.u.resize(N + 1);
    r.u(0) = 0;
    if (lambda > 0)
    {
        // NGF: solve (1/xi^2) G - G'' = (1/xi^2) G_loc
        // with the fixed off-diagonals of the tables
        const bool zeroGradient =
            settings_.base == columnSettings::baseFluidity::zeroGradient;
        const double G0 =
            settings_.base == columnSettings::baseFluidity::local
          ? baseLocalFluidity(mu, pg) : 0;
        tridiagonalSystem& sys = r.system;
        assemble(sys, G0, r.coeffA, r.coeffB, mu, pg, lambda);
        const Eigen::Index n = sys.diag.size();
        sys.scratchC.resize(n);
        sys.scratchD.resize(n);
        twistedSolve
        (
            n, fluxLower_.data(), sys.diag.data(), fluxUpper_.data(),
            sys.rhs.data(), sys.scratchC.data(), sys.scratchD.data(),
            r.G.data() + (zeroGradient ? 0 : 1)
        );
        if (!zeroGradient)
        {
            r.G(0) = G0;
        }
        for (int j = 0; j < N; ++j)
        {
            r.u(j+1) = r.u(j) + mu*0.5*(r.G(j) + r.G(j+1))*(r.z(j+1) - r.z(j));
        }
    }
    else
    {
        // Local mu(I): G = G_loc pointwise (Eq. 8, G_loc/sqrt(W) per C_i
        // value); u by the trapezoid rule on the mesh refined by the steps,
        // with one-sided values at each step
        const double sqrtPg = std::sqrt(pg);
        const Eigen::Index nMat = Eigen::Index(materials_.size());
        Eigen::VectorXd& f = r.coeffA;
        f.resize(nMat);
        for (Eigen::Index m = 0; m < nMat; ++m)
        {
            const material& mat = materials_[m];
            f(m) = localFluidity(mu, 1, mat.rho, mat.d, mat.law)*sqrtPg;
        }
        for (int j = 0; j <= N; ++j)
        {
            r.G(j) = f(nodeMat_[j])*nodeSqrtW_(j);
        }
        const uPoint* pt = uPoints_.data();
        for (int j = 0; j < N; ++j)
        {
            const uPoint* end = uPoints_.data() + uEnd_[j];
            double du = 0;
            for (; pt != end; pt += 2)
            {
                const double Gp = f(pt[0].mat)*pt[0].sqrtW;
                const double Gq = f(pt[1].mat)*pt[1].sqrtW;
                du += 0.5*(Gp + Gq)*(pt[1].z - pt[0].z);
            }
            r.u(j+1) = r.u(j) + mu*du;
        }
    }

    // Shear rate (Eq. 6) and inertial number I = gammaDot d sqrt(rho/P) at
    // the nodes (at the free surface, at the centre of the top half-cell)
    const double invSqrtPg = 1/std::sqrt(pg);
    r.gammaDot = mu*r.G;
    r.I = (invSqrtPg*r.gammaDot).cwiseProduct(nodeIScale_);

    msg << "flowing: surface velocity " << r.u(N) << " m/s";
    r.message = msg.str();
}

} // End namespace granularCore

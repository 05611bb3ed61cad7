/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::inclinedColumn

Description
    Steady, fully developed flow of a granular layer of thickness H on a
    slope theta (Cui et al. Section 3.3):

      - mu = tan(theta) through the whole layer (momentum balance);
      - pressure, either lithostatic,
            P(z) = phi g cos(theta) int_z^H rho(C_i(z')) dz',
        or the paper's simplification P = rho(C_i(z)) phi g cos(theta) (H - z);
        phi is the constant settings.phi, or optionally a profile phi(z)
        (for instance measured in DEM), then inside the integral:
            P(z) = g cos(theta) int_z^H phi(z') rho(C_i(z')) dz'
        (localDensity: P = phi(z) rho(C_i(z)) g cos(theta) (H - z));
      - local model (lambda = 0): G = G_loc of Eq. 8 pointwise;
      - NGF model (lambda > 0): the bounded form of Eqs. 7 and 9,
            (1/xi^2) G - G'' = (1/xi^2) G_loc,   1/xi^2 = |mu - mu1bar|/(lambda d)^2,
        with G'(H) = 0 at the free surface and, at the base, one of
            zero          G(0) = 0, the paper's condition (Section 3.3,
                          with dG/dz = 0 at the free surface);
            local         G(0) = G_loc(0), the local fluidity of the basal
                          material: the wall neither adds nor removes
                          fluidity relative to the bulk law;
            zeroGradient  G'(0) = 0: no fluidity flux through the wall.
        The paper notes that its model "cannot capture the slight increase
        in shearing between the flowing and basal particle layers"; in fast
        flows G(0) = 0 removes that basal shear. The other two conditions
        are this project's options (validation/profiles measures them
        against the DEM);
      - u(z) = int_0^z mu G dz' (Eq. 6: gammaDot = mu G).

    Discretisation: vertex-centred finite volumes on N cells (N+1 nodes,
    node 0 on the base). The dual-cell integrals of 1/xi^2 and of
    (1/xi^2) G_loc are split at the concentration profile's breakpoints;
    on each piece C_i is taken at the midpoint and G_loc ~ sqrt(P) is
    integrated exactly for a linear P, so neither a sharp C_i step nor the
    free surface (P -> 0, where G_loc has an infinite slope) reduces the
    order below two; a step that falls on a node (the usual case: a step at
    a round height on a uniform mesh) gives the cleanest convergence. The
    tridiagonal system is solved directly (the Thomas algorithm from both
    ends, solveTridiagonalTwisted, O(N)); u is integrated with the
    trapezoid rule, piecewise across breakpoints for the local model whose
    G jumps at a step.

    Everything that depends only on the mesh, the material and C_i(z) (not
    on tan(theta) or lambda) is tabulated once, at construction: the node
    heights, the pieces of every dual cell with their length, the mean of
    sqrt(W) (W = P/(phi g cos(theta)), the pressure without its slope
    factor) and an index into the distinct C_i values (with d, rho and the
    mixture law of each), and the flux terms of the system. A solve then
    evaluates Eqs. 8 and 9 once per distinct C_i value, assembles the
    system by multiply-adds over the pieces and solves it: no profile
    look-up, pressure integral or allocation per cell. The tables take
    memory of O(N) per column and their set-up costs a few solves; they
    serve every slope and lambda (solve(result, theta, lambda)), so that a
    sweep over these sets up once.

    The mesh is uniform (default) or graded towards the free surface with
    z = H (1 - (1 - s)^2), s uniform. In the local model G = G_loc ~
    sqrt(H - z) near the surface, which limits the trapezoid rule for u to
    order 1.5 on a uniform mesh; the graded mesh makes sqrt(H - z) smooth in
    s and restores order two.

    Outcome: flowing; static (mu <= mu1bar everywhere: the zero profile);
    or noSteadyState (mu >= mu2bar somewhere: accelerating flow, reported
    with the lowest height where it happens; the profile is not computed).

\*---------------------------------------------------------------------------*/

#ifndef granularCore_inclinedColumn_H
#define granularCore_inclinedColumn_H

#include "mixtureRheology.H"
#include "concentrationProfile.H"

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace granularCore
{

struct columnSettings
{
    enum class meshGrading { uniform, surface };
    enum class pressureModel { lithostatic, localDensity };
    enum class baseFluidity { zero, local, zeroGradient };

    double theta = 0;       //!< slope angle [rad]
    double H = 0;           //!< layer thickness [m]
    double phi = 0.6;       //!< solid volume fraction
    double g = 9.81;        //!< gravity [m/s^2]
    double lambda = 0.4;    //!< NGF amplitude; 0 selects the local model
    int nCells = 400;
    meshGrading grading = meshGrading::uniform;
    pressureModel pressure = pressureModel::lithostatic;
    baseFluidity base = baseFluidity::zero;   //!< NGF condition at z = 0

    //- Throw inputError naming the setting unless all are in range
    void validate() const;
};


//- Name of a base condition ("zero", "local", "zeroGradient"), and the
//  condition of a name (throws inputError naming key otherwise)
const char* baseFluidityName(columnSettings::baseFluidity b);
columnSettings::baseFluidity baseFluidityFromName
(
    const std::string& name,
    const std::string& key = "baseFluidity"
);


//- Coefficients of the tridiagonal system for G at nodes 1..N (G(0) given:
//  base zero or local) or 0..N (base zeroGradient)
struct tridiagonalSystem
{
    Eigen::VectorXd lower, diag, upper, rhs;   // lower(0), upper(N-1) unused

    //- Scratch of the elimination, kept to avoid allocation on repeat solves
    Eigen::VectorXd scratchC, scratchD;
};

//- Solve a tridiagonal system in O(N) (Thomas algorithm; the NGF matrix is
//  a symmetric M-matrix, so no pivoting is needed). x may be a segment of a
//  larger vector.
void solveTridiagonal(tridiagonalSystem& s, Eigen::Ref<Eigen::VectorXd> x);

//- The same by the Thomas algorithm run from both ends at once (twisted
//  factorisation, meeting in the middle row): the two halves' recurrences
//  overlap in the processor. For diagonally dominant systems (as the NGF
//  matrix); inclinedColumn's solve uses it.
void solveTridiagonalTwisted
(
    tridiagonalSystem& s,
    Eigen::Ref<Eigen::VectorXd> x
);


enum class columnStatus { flowing, staticLayer, noSteadyState };


struct columnResult
{
    columnStatus status = columnStatus::flowing;

    //- Lowest height where mu >= mu2bar (noSteadyState only)
    double zNoSteadyState = 0;

    //- One-line description of the outcome
    std::string message;

    //- Node values, base (index 0) to free surface (index N)
    Eigen::VectorXd z, Ci, P, mu1, mu2, G, gammaDot, I, u;

    //- Workspace of the solve (reused: a repeated solve of the same size
    //  allocates nothing): the NGF system's diagonal and right-hand side
    //  (its off-diagonals are fixed, in the column's tables) and two
    //  coefficients per distinct C_i value
    tridiagonalSystem system;
    Eigen::VectorXd coeffA, coeffB;
};




class inclinedColumn
{
    const mixtureRheology& mixture_;
    const concentrationProfile& concentration_;

    //- Solid fraction profile phi(z), or null for the constant settings.phi
    const concentrationProfile* solidFraction_;

    columnSettings settings_;

    //- mu = tan(theta) and phi g cos(theta) (g cos(theta) with a phi(z)
    //  profile, whose phi is then inside weight())
    double mu_, pg_;

    //- Concentration steps strictly inside the layer, ascending
    std::vector<double> steps_;

    // Tables of the mesh and the material (independent of theta, lambda)

    //- One C_i value: its diameter, density and mixture law
    struct material
    {
        double Ci, d, rho;
        muILaw law;
    };

    //- The pieces of one dual cell with one material (pieces lie between
    //  the cell's ends, its midpoint and the concentration steps): the
    //  unknown, the material, the summed length and the summed
    //  length x mean of sqrt(W) over the pieces
    struct piece
    {
        int unknown;
        int mat;
        double len, lenSqrtW;
    };

    //- One end of a trapezoid of the local model's u (node or step side)
    struct uPoint
    {
        double z, sqrtW;
        int mat;
    };

    std::vector<material> materials_;

    //- Node heights; per node: material (C_i from above, below at the
    //  surface), W and d sqrt(rho/W) (0 where W = 0; at the surface W is
    //  taken at the centre of the top half-cell)
    Eigen::VectorXd z_, nodeW_, nodeSqrtW_, nodeIScale_;
    std::vector<int> nodeMat_;

    //- The NGF assembly: pieces (merged per unknown and material) from
    //  the free surface down; the fixed part of the system (the flux
    //  terms: off-diagonals and their share of the diagonal); and
    //  1/(z_{j+1} - z_j) per cell
    std::vector<piece> pieces_;
    Eigen::VectorXd fluxLower_, fluxDiag_, fluxUpper_, invH_;

    //- Node values of the result that the tables fix
    Eigen::VectorXd nodeCi_, nodeMu1_, nodeMu2_;

    //- Trapezoid ends of the local u, in pairs, cell by cell from the
    //  base (cell j has the points [uEnd_[j-1], uEnd_[j]))
    std::vector<uPoint> uPoints_;
    std::vector<int> uEnd_;

    //- Smallest mu1bar and mu2bar over the nodes and both sides of every
    //  step, and the step sides (height, mu2bar) for the lowest-acceleration
    //  search
    double minMu1_, minMu2_;
    std::vector<std::pair<double, double>> stepMu2_;

    //- Index of the material of C_i (a new entry unless C_i equals one
    //  of the last few added)
    int materialOf(double Ci);

    //- Build the tables
    void tabulate();

    //- Quantities at one point of the layer
    struct pointState
    {
        double Ci, d, rho, P;
        muILaw law;
    };

    pointState at(double z, double Ci, double pg) const;

    //- Pressure at z for grain density rho (rho used by the local-density
    //  pressure model only) and pg (phi g cos(theta), or g cos(theta))
    double pressure(double z, double rho, double pg) const;

    //- baseLocalFluidity at mu = tan(theta) and pg
    double baseLocalFluidity(double mu, double pg) const;

    //- solve at mu = tan(theta), pg and lambda
    void solveWith
    (
        columnResult& r,
        double mu,
        double pg,
        double lambda
    ) const;

    //- Integral of the grain density rho over [a, b] (of phi rho with a
    //  solid fraction profile: exact for the piecewise-linear profiles)
    double weight(double a, double b) const;

    //- phi(z) of the profile, or 1 when phi is the constant in pg_
    double solidFraction(double z) const
    {
        return solidFraction_ ? solidFraction_->value(z) : 1;
    }

public:

    //- Construct. mixture, concentration and (when given) solidFraction
    //  are referenced, not copied: they must outlive the column.
    //  solidFraction (optional) replaces settings.phi by a profile phi(z),
    //  which must be > 0 over [0, H] (inputError "solidFraction").
    inclinedColumn
    (
        const mixtureRheology& mixture,
        const concentrationProfile& concentration,
        const columnSettings& settings,
        const concentrationProfile* solidFraction = nullptr
    );

    const columnSettings& settings() const noexcept { return settings_; }

    //- Node heights of the mesh
    void nodes(Eigen::VectorXd& z) const;

    Eigen::VectorXd nodes() const
    {
        Eigen::VectorXd z;
        nodes(z);
        return z;
    }

    //- Assemble the NGF system on nodes() (exposed for verification). G0
    //  is the imposed base value (zero or local base), unused for
    //  zeroGradient.
    void assemble(tridiagonalSystem& sys, double G0 = 0) const;

private:

    //- assemble with the per-C_i coefficient workspace k, kf, at
    //  mu = tan(theta), pg and lambda
    void assemble
    (
        tridiagonalSystem& sys,
        double G0,
        Eigen::VectorXd& k,
        Eigen::VectorXd& kf,
        double mu,
        double pg,
        double lambda
    ) const;

public:


    //- The local fluidity G_loc at the base (z = 0), Eq. 8
    double baseLocalFluidity() const;

    //- Solve; result storage is reused when already of the right size
    void solve(columnResult& result) const;

    //- Solve at another slope theta [rad] and lambda on the same tables
    //  (the result equals that of a column constructed with them). lambda
    //  must be > 0 if the column's is, and 0 if it is 0; out of range:
    //  inputError naming "theta" or "lambda".
    void solve(columnResult& result, double theta, double lambda) const;

    columnResult solve() const
    {
        columnResult r;
        solve(r);
        return r;
    }
};

} // End namespace granularCore

#endif

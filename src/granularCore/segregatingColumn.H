/*---------------------------------------------------------------------------*\
  rockIceFoam: granularCore

Class
    granularCore::segregatingColumn

Description
    Transient segregation of a rock-ice layer on a slope, in 1D (z normal
    to the slope, base z = 0, free surface z = H): the ice concentration
    C_i(z, t) obeys the advection-diffusion-segregation equation

        dC/dt + d/dz(F_seg) = d/dz(D dC/dz),   F_seg = 0 = D dC/dz at z = 0, H

    with the closures of segregationClosure (F_seg = m C (1 - C) S,
    D = A m dbar^2, m the closure's mobility at each face: gammaDot, or with
    mobility fluctuation gammaDot (1 + beta I^-1/2) from the column's
    pressure; the closure's frictionRatio is set from the mixture's contact
    laws). The shear rate is quasi-steady: the steady
    column of inclinedColumn (local mu(I) or NGF, contact-probability
    mixture) is re-solved on the current C_i(z) every shearInterval steps,
    so the velocity profile sharpens as the mixture segregates. A
    prescribed uniform shear rate can be chosen instead (verification
    against constant-coefficient solutions).

    Discretisation: nCells finite volumes of equal width on [0, H], whose
    faces are the nodes of inclinedColumn's uniform mesh (same nCells), so
    gammaDot is read at the faces without interpolation. The column sees
    C_i as the piecewise-linear interpolant of the cell values.
    Segregation flux at an interior face between cells a (below) and b
    (above), with q = m S(C_face), C_face the mean of the two:

        F = max(q, 0) C_a (1 - C_b) + min(q, 0) C_b (1 - C_a)

    (upwinded in the direction each species moves: the flux out of a cell
    vanishes when the moving species is absent there or the receiving cell
    is full of it), explicit, with the time step limited to
    cfl dz/(2 max|q|) (cfl <= 1 keeps C in [0, 1]); zero flux through the
    base and the surface. Diffusion: central, backward Euler (an M-matrix:
    bounded for any time step). Both parts are conservative: the cell sum
    of C changes only by round-off. First order in dz for the segregation
    flux (upwinding), second for the diffusion.

    scheme vanLeer (default upwind): the two cell values of the flux are
    replaced by limited linear reconstructions at the face from their own
    cell (MUSCL with the van Leer limiter, van Leer 1979, J. Comput. Phys.
    32, 101: C_a -> C_a + phi(r) (C_a - C_{a-1})/2, r = (C_b - C_a)/
    (C_a - C_{a-1}), phi(r) = (r + |r|)/(1 + |r|), and alike for C_b from
    above), first order in the cells next to the base and the surface. The
    reconstructions stay between neighbouring cell values, so C stays in
    [0, 1] for cfl <= 1/2 (the time step is halved against upwind: the
    forward-Euler MUSCL bound); second order in dz where C is smooth
    (steady-profile convergence in Test-segregation).

    Output: a time series (t, COM_i, COM_r, Delta COM / Delta COM_fin with
    Delta COM_fin = H/2, the perfectly segregated state, as in the DEM
    post-processing), and the final C_i and velocity profiles.

\*---------------------------------------------------------------------------*/

#ifndef granularCore_segregatingColumn_H
#define granularCore_segregatingColumn_H

#include "inclinedColumn.H"
#include "segregationVelocity.H"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace granularCore
{

struct segregationSettings
{
    enum class shearModel { column, uniform };
    enum class fluxScheme { upwind, vanLeer };

    double endTime = 0;         //!< [s]
    double maxDeltaT = 0.1;     //!< upper bound of the time step [s]
    double cfl = 0.5;           //!< segregation Courant number (<= 1)
    int shearInterval = 1;      //!< steps between shear-rate updates
    double writeInterval = 0;   //!< time-series interval [s]; 0: every step
    shearModel shear = shearModel::column;
    double gammaDot = 0;        //!< uniform shear rate (shear uniform) [1/s]
    fluxScheme scheme = fluxScheme::upwind;     //!< segregation flux

    //- Throw inputError "segregation.<key>" unless in range
    void validate() const;
};


struct segregationSample
{
    double t, comIce, comRock, dComOverFin;
};


struct segregationResult
{
    //- Cell centres and final cell values of C_i
    Eigen::VectorXd zc, Ci;

    //- Final steady column on the final C_i (nodes)
    columnResult column;

    //- Time series
    std::vector<segregationSample> series;

    //- Steps taken and column solves
    long steps = 0, columnSolves = 0;

    //- Column outcome of the last solve (flowing / static / noSteadyState)
    columnStatus status = columnStatus::flowing;
    std::string message;
};


class segregatingColumn
{
    const mixtureRheology& mixture_;
    columnSettings column_;
    segregationClosure closure_;
    segregationSettings settings_;

public:

    segregatingColumn
    (
        const mixtureRheology& mixture,
        const columnSettings& column,
        const segregationClosure& closure,
        const segregationSettings& settings
    );

    //- Cell centres of the finite-volume mesh
    Eigen::VectorXd centres() const;

    //- Shear rate at the nnodes = nCells + 1 faces for cell values C
    //  (column solve or the uniform value). Returns the column status.
    columnStatus shearRate
    (
        const Eigen::VectorXd& C,
        Eigen::VectorXd& gammaDot,
        columnResult& work
    ) const;

    //- Centres of mass of ice and rock, and Delta COM / (H/2)
    segregationSample sample(double t, const Eigen::VectorXd& C) const;

    //- Integrate from C0 (cell values in [0, 1]) to endTime. The run stops
    //  early, with the status and message set, if the column has no
    //  steady state (mu >= mu2bar somewhere).
    segregationResult run(const Eigen::VectorXd& C0) const;

    //- Uniform start
    segregationResult run(double C0) const
    {
        return run(Eigen::VectorXd::Constant(column_.nCells, C0));
    }
};

} // End namespace granularCore

#endif

/*---------------------------------------------------------------------------*\
  rockIceFoam

Application
    segregatingColumn

Description
    Transient segregation of an inclined rock-ice layer in 1D, from a well-
    mixed start: C_i(z, t) from the advection-diffusion-segregation equation
    with the size-and-density closures of granularCore (segregationVelocity.H)
    and the shear rate of the steady column (ngfColumn's solver: local mu(I)
    or NGF, contact-probability mixture) re-solved on the current C_i(z), so
    the velocity profile sharpens as the mixture segregates. A sibling of
    ngfColumn on the same case dictionaries: the material from
    constant/granularProperties (the closure coefficients from its
    sizeDensityCoeffs when present, as rockIceFoam's sizeDensity model), the
    column and the run from system/segregatingColumnDict (read by
    columnInput, shared with ngfColumn).

    Writes postProcessing/segregatingColumn/timeseries.csv (t, t/sqrt(H/g),
    COM_i, COM_r, Delta COM / Delta COM_fin) and profile.csv (final z, z/H,
    C_i, u, u/sqrt(gH), gammaDot, G); prints t_seg, the first time the
    rising species' centre of mass reaches 90 % of its final rise (the DEM
    runner's definition, Cui et al. Section 3.1).

    \verbatim
    // system/segregatingColumnDict
    theta       20;          // slope [deg]
    H           0.1;         // layer thickness [m]
    nCells      100;
    pressure    lithostatic; // lithostatic | localDensity
    initial     0.5;         // well-mixed start: C_i everywhere
    segregation
    {
        endTime         60;     // [s]
        maxDeltaT       0.05;   // [s]
        cfl             0.5;
        shearInterval   1;      // steps between column re-solves
        writeInterval   0.5;    // [s]
        shear           column; // column | uniform (then gammaDot [1/s])
        scheme          upwind; // segregation flux: upwind | vanLeer (TVD)
    }
    // closure { CS 0.26; CD 0.081; A 0.042; kappa 0; kappaRho 0; frictionFactor 1;
    //           mobility shearRate; beta 0; densityFriction none; nRho 1; }
    //                          // overrides of sizeDensityCoeffs (both read
    //                          // by readSegregationClosure)
    \endverbatim

Usage
    segregatingColumn [-case dir] [-dict file] [-endTime s] [-nCells N]
                      [-output dir] [-quiet]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "UPstream.H"
#include "OSspecific.H"
#include "columnInput.H"
#include "segregatingColumn.H"
#include "inputError.H"
#include "segregationClosureDict.H"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace Foam;

namespace
{

//- Write text to path through a temporary file renamed into place
void writeAtomically(const std::string& path, const std::string& text)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream os(tmp);
        os << text;
        if (!os)
        {
            FatalErrorInFunction << "Cannot write " << tmp.c_str() << nl
                << exit(FatalError);
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        FatalErrorInFunction << "Cannot rename " << tmp.c_str() << " to "
            << path.c_str() << nl << exit(FatalError);
    }
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient 1D segregation of an inclined rock-ice layer from a"
        " well-mixed start, with the shear rate of the steady NGF column"
        " re-solved on the current concentration"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "Dictionary (default: system/segregatingColumnDict)");
    argList::addOption("endTime", "s", "Override segregation.endTime");
    argList::addOption("nCells", "N", "Override nCells");
    argList::addOption
    (
        "output", "dir",
        "Output folder, relative to the case (default: postProcessing/segregatingColumn)"
    );
    argList::addBoolOption("quiet", "Print only the summary lines");

    argList args(argc, argv, false, false, false);

    const columnInput input(args, "segregatingColumnDict");
    const fileName& caseDir = input.caseDir();
    const fileName& propsFile = input.propsFile();
    const fileName& dictFile = input.columnFile();
    const dictionary& propsDict = input.propsDict();
    const dictionary& dict = input.columnDict();
    const granularProperties& props = input.props();
    if (!props.isMixture())
    {
        FatalIOErrorInFunction(propsDict)
            << "segregatingColumn needs a two-species mixture (mixture"
            << " contactProbability or concentrationWeighted) in "
            << propsFile << nl << exit(FatalIOError);
    }

    // theta is required here (no slope from constant/g), g defaults to 9.81
    granularCore::columnSettings cs = input.settings(100, 1000000, false);
    if (args.found("nCells"))
    {
        cs.nCells = args.get<label>("nCells");
    }
    if (cs.grading != granularCore::columnSettings::meshGrading::uniform)
    {
        FatalIOErrorInFunction(dict)
            << "Invalid entry mesh " << columnInput::meshNames[cs.grading]
            << " in " << dictFile << nl
            << "    segregatingColumn solves on a uniform mesh only" << nl
            << exit(FatalIOError);
    }
    const scalar C0 = dict.getCheck<scalar>("initial", scalarMinMax(0, 1));

    // The closure as rockIceFoam's sizeDensity reads it (its own entries
    // allowed and unused here), then the overrides of closure { }
    granularCore::segregationClosure closure;
    if (propsDict.found("sizeDensityCoeffs"))
    {
        closure = readSegregationClosure
        (
            propsDict.subDict("sizeDensityCoeffs"), closure,
            {"U", "p", "scheme", "direction", "directionField"}
        );
    }
    if (dict.found("closure"))
    {
        closure = readSegregationClosure(dict.subDict("closure"), closure);
    }

    const dictionary& sd = dict.subDict("segregation");
    granularCore::segregationSettings ss;
    ss.endTime = sd.get<scalar>("endTime");
    if (args.found("endTime"))
    {
        ss.endTime = args.get<scalar>("endTime");
    }
    ss.maxDeltaT = sd.getOrDefault<scalar>("maxDeltaT", ss.maxDeltaT);
    ss.cfl = sd.getOrDefault<scalar>("cfl", ss.cfl);
    ss.shearInterval = sd.getOrDefault<label>("shearInterval", ss.shearInterval);
    ss.writeInterval = sd.getOrDefault<scalar>("writeInterval", ss.writeInterval);
    const word shear = sd.getOrDefault<word>("shear", "column");
    if (shear == "uniform")
    {
        ss.shear = granularCore::segregationSettings::shearModel::uniform;
        ss.gammaDot = sd.get<scalar>("gammaDot");
    }
    else if (shear != "column")
    {
        FatalIOErrorInFunction(sd)
            << "Unknown shear " << shear << " in " << dictFile
            << " (valid: column, uniform)" << nl << exit(FatalIOError);
    }
    const word scheme = sd.getOrDefault<word>("scheme", "upwind");
    if (scheme == "vanLeer")
    {
        ss.scheme = granularCore::segregationSettings::fluxScheme::vanLeer;
    }
    else if (scheme != "upwind")
    {
        FatalIOErrorInFunction(sd)
            << "Unknown segregation scheme " << scheme << " in " << dictFile
            << " (valid: upwind, vanLeer)" << nl << exit(FatalIOError);
    }

    const granularCore::mixtureRheology& mixture = props.mixtureRheology();
    granularCore::segregationResult r;
    try
    {
        const granularCore::segregatingColumn column(mixture, cs, closure, ss);
        r = column.run(C0);
    }
    catch (const granularCore::inputError& e)
    {
        FatalIOErrorInFunction(dict)
            << "Bad input " << e.key().c_str() << " (" << dictFile << " or "
            << propsFile << "): " << e.what() << nl << exit(FatalIOError);
    }

    const bool quiet = args.found("quiet");
    const double tScale = std::sqrt(cs.H/cs.g);
    const double uScale = std::sqrt(cs.g*cs.H);

    // t_seg: the rising species reaches 90 % of its final rise
    const auto& s = r.series;
    const bool iceRises = s.back().dComOverFin >= 0;
    auto rise = [&](const granularCore::segregationSample& x)
    {
        return iceRises ? x.comIce - s.front().comIce : x.comRock - s.front().comRock;
    };
    double tSeg = s.back().t;
    const double finalRise = rise(s.back());
    for (const auto& x : s)
    {
        if (finalRise > 0 && rise(x) >= 0.9*finalRise)
        {
            tSeg = x.t;
            break;
        }
    }

    if (!quiet)
    {
        props.writeSummary(Info);
        Info<< "Closure: " << segregationClosureSummary(closure).c_str() << nl
            << "Column: theta " << cs.theta*180/M_PI << " deg, H " << cs.H
            << " m, " << cs.nCells << " cells, C_i(0) = " << C0 << nl;
    }

    if (r.status == granularCore::columnStatus::noSteadyState)
    {
        Info<< "segregatingColumn: " << r.message.c_str() << nl
            << "Nothing written." << endl;
        UPstream::exit(2);
    }

    Info<< "segregatingColumn: " << r.steps << " steps, " << r.columnSolves
        << " column solves, t = " << s.back().t << " s ("
        << s.back().t/tScale << " sqrt(H/g)); final column: "
        << r.message.c_str() << nl
        << "dCOM/dCOM_fin = " << s.back().dComOverFin
        << "  t_seg = " << tSeg << " s = " << tSeg/tScale << " sqrt(H/g)"
        << " (" << (iceRises ? "ice" : "rock") << " rises)" << nl;

    const fileName outDir
    (
        caseDir/args.getOrDefault<fileName>("output", "postProcessing/segregatingColumn")
    );
    mkDir(outDir);

    std::ostringstream head;
    head << "# segregatingColumn (rockIceFoam)\n"
         << "# theta_deg " << cs.theta*180/M_PI << " H " << cs.H << " g " << cs.g
         << " nCells " << cs.nCells << " lambda " << cs.lambda << " phi " << cs.phi
         << " initial " << C0 << "\n"
         << "# CS " << closure.CS << " CD " << closure.CD << " A " << closure.A
         << " kappa " << closure.kappa << " kappaRho " << closure.kappaRho
         << " frictionFactor " << closure.frictionFactor
         << " mobility "
         << (closure.mobility
             == granularCore::segregationClosure::mobilityModel::fluctuation
             ? "fluctuation" : "shearRate")
         << " beta " << closure.beta << " densityFriction "
         << (closure.densityFriction
             == granularCore::segregationClosure::densityFrictionModel::contactRatio
             ? "contactRatio" : "none")
         << " nRho " << closure.nRho
         << "\n# t_seg_s " << tSeg << " t_seg_scaled " << tSeg/tScale
         << " dCOM_over_fin " << s.back().dComOverFin
         << " status " << r.message << "\n";

    std::ostringstream ts;
    ts << head.str() << "t,t_scaled,com_ice,com_rock,dCOM_over_fin\n";
    ts << std::setprecision(10);
    for (const auto& x : s)
    {
        ts << x.t << ',' << x.t/tScale << ',' << x.comIce << ',' << x.comRock
           << ',' << x.dComOverFin << '\n';
    }
    writeAtomically(outDir/"timeseries.csv", ts.str());

    std::ostringstream pr;
    pr << head.str() << "z,zOverH,Ci,u,uOverSqrtGH,gammaDot,G\n" << std::setprecision(10);
    const granularCore::columnResult& c = r.column;
    const int N = cs.nCells;
    for (int k = 0; k <= N; ++k)
    {
        const bool have = c.z.size() == N + 1;
        const double z = have ? c.z(k) : k*cs.H/N;
        const double u = have ? c.u(k) : 0;
        pr << z << ',' << z/cs.H << ',' << (have ? c.Ci(k) : 0) << ',' << u << ','
           << u/uScale << ',' << (have ? c.gammaDot(k) : 0) << ','
           << (have ? c.G(k) : 0) << '\n';
    }
    writeAtomically(outDir/"profile.csv", pr.str());
    Info<< "Wrote " << (outDir/"timeseries.csv").c_str() << " and profile.csv" << endl;

    UPstream::exit(0);
    return 0;
}

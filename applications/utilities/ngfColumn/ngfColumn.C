/*---------------------------------------------------------------------------*\
  rockIceFoam

Application
    ngfColumn

Description
    Steady profile of an inclined granular layer (rock, ice or a rock-ice
    mixture) from the same case dictionaries as rockIceFoam: the material
    and the selected effects from constant/granularProperties, the column
    (slope, thickness, mesh, C_i(z)) from system/ngfColumnDict.

    Solves the local mu(I) rheology (Eq. 1 with the contact-probability
    coefficients of Eqs. 2-5) or the non-local granular fluidity equation
    (Eqs. 6-9) of Cui et al. in milliseconds (or the older rock-ice models'
    concentration-weighted one-species law: mixture concentrationWeighted);
    see granularCore's
    inclinedColumn for the discretisation. Writes
    postProcessing/ngfColumn/profile.csv and profile.h5 (z, z/H, u,
    u/sqrt(gH), G, gammaDot, I, C_i, mu1bar, mu2bar, P).

    Outcomes: a flowing profile; a static layer (tan(theta) <= mu1bar
    everywhere: zero profile, a message, exit 0); no steady state
    (tan(theta) >= mu2bar somewhere: reported with the height, nothing
    written, exit 2). Bad input: FatalIOError naming the key and file.
    The input is read by columnInput (src/granularRheology), shared with
    segregatingColumn.

    \verbatim
    // system/ngfColumnDict
    theta       16;          // slope [deg]; default: from constant/g
    H           0.1;         // layer thickness [m]
    nCells      400;
    mesh        uniform;     // uniform | surfaceGraded
    pressure    lithostatic; // lithostatic | localDensity (the paper's)
    baseFluidity zero;       // NGF at the base: zero (G = 0, the paper's) |
                             // local (G = G_loc) | zeroGradient (as the base
                             // patch of rockIceFoam's 0/G)
    concentration            // C_i(z) (mixtures only)
    {
        type    step;        // uniform | step | table
        zStep   0.05;        // step: height [m]; below, above: C_i
        below   0.3;
        above   0.95;
        // value 0.5;        // uniform
        // file  "constant/CiProfile";  // table: rows 'z C_i'
        // normalised false;            // table z given as z/H
    }
    // Optional, for validation studies (defaults: off):
    // solidFraction { type table; file "constant/phiProfile"; normalised true; }
    //                          // phi(z) (uniform | step | table, as
    //                          // concentration) in the pressure, replacing
    //                          // granularProperties' phi
    // richardson   false;      // true: Richardson extrapolation of the
    //                          // nCells and 2 nCells solves (higher order
    //                          // where the profile is smooth; about 3x the
    //                          // cost of one solve); also -richardson
    // mixtureWeights concentration;  // deprecated (Warning; removed in the
    //                          // next release): select the law in
    //                          // granularProperties, mixture
    //                          // concentrationWeighted
    \endverbatim

Usage
    ngfColumn [-case dir] [-dict file] [-nCells N] [-lambda value]
              [-theta deg] [-output dir] [-noWrite] [-plot]
              [-benchmark repeats] [-quiet] [-richardson]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "UPstream.H"
#include "OSspecific.H"
#include "columnInput.H"
#include "inclinedColumn.H"
#include "richardsonColumn.H"
#include "inputError.H"
#include "columnOutput.H"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

using namespace Foam;

namespace
{

std::string str(double x)
{
    std::ostringstream os;
    os.precision(10);
    os << x;
    return os.str();
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Steady profile of an inclined granular layer (local mu(I) or"
        " non-local granular fluidity, contact-probability rock-ice mixture)"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "Column dictionary (default: system/ngfColumnDict)");
    argList::addOption("nCells", "N", "Override nCells of the column dictionary");
    argList::addOption("lambda", "value", "Override the NGF lambda (0: local model)");
    argList::addOption("theta", "deg", "Override the slope angle");
    argList::addBoolOption("noWrite", "Do not write profile files");
    argList::addOption
    (
        "output", "dir",
        "Output folder, relative to the case (default: postProcessing/ngfColumn)"
    );
    argList::addBoolOption("quiet", "Print only the outcome line");
    argList::addBoolOption
    (
        "plot",
        "Also write profile.png (plotProfile.py with $ROCKICE_PYTHON)"
    );
    argList::addOption("benchmark", "repeats", "Time the solve over repeats (median)");
    argList::addBoolOption
    (
        "richardson",
        "Richardson extrapolation of the nCells and 2 nCells solves"
        " (as richardson true in the column dictionary)"
    );

    argList args(argc, argv, false, false, false);

    const columnInput input(args, "ngfColumnDict");
    const fileName& caseDir = input.caseDir();
    const fileName& propsFile = input.propsFile();
    const fileName& columnFile = input.columnFile();
    const dictionary& columnDict = input.columnDict();
    const granularProperties& props = input.props();

    granularCore::columnSettings s = input.settings(400, 100000000, true);
    if (args.found("theta"))
    {
        s.theta = args.get<scalar>("theta")*M_PI/180;
    }
    s.lambda = args.getOrDefault<scalar>("lambda", s.lambda);
    if (args.found("nCells"))
    {
        s.nCells = args.get<label>("nCells");
    }

    const granularCore::concentrationProfile C = input.concentration(s.H);

    // Optional study settings: phi(z) in the pressure, mixture weights
    std::unique_ptr<granularCore::concentrationProfile> phiProfile;
    if (columnDict.found("solidFraction"))
    {
        phiProfile.reset
        (
            new granularCore::concentrationProfile
            (
                input.profile(columnDict.subDict("solidFraction"), s.H)
            )
        );
    }
    const granularCore::mixtureRheology mixture(input.mixtureRheology());

    // Richardson extrapolation of N and 2N (dictionary switch or option;
    // a non-boolean entry is a FatalIOError naming the key and the file)
    const bool richardson =
        args.found("richardson")
     || columnDict.getOrDefault<bool>("richardson", false);

    const granularCore::inclinedColumn column = checkedInput(columnDict, [&]
    {
        return granularCore::inclinedColumn(mixture, C, s, phiProfile.get());
    });
    std::unique_ptr<granularCore::richardsonColumn> extrapolated;
    if (richardson)
    {
        extrapolated.reset
        (
            checkedInput(columnDict, [&]
            {
                return new granularCore::richardsonColumn
                (
                    mixture, C, s, phiProfile.get()
                );
            })
        );
    }

    // Solve (timed in-process; -benchmark repeats the solve; with
    // Richardson, both solves and the extrapolation)
    granularCore::columnResult r, rCoarse, rFine;
    const label repeats = args.getOrDefault<label>("benchmark", 1);
    std::vector<double> us;
    for (label k = 0; k < max(repeats, label(1)); ++k)
    {
        const auto t0 = std::chrono::steady_clock::now();
        if (extrapolated)
        {
            extrapolated->solve(r, rCoarse, rFine);
        }
        else
        {
            column.solve(r);
        }
        const auto t1 = std::chrono::steady_clock::now();
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    std::sort(us.begin(), us.end());
    const double medianUs = us[us.size()/2];

    const bool quiet = args.found("quiet");
    if (!quiet)
    {
        props.writeSummary(Info);
        Info<< "Column: theta = " << s.theta*180/M_PI << " deg, H = " << s.H
            << " m, phi = "
            << (phiProfile ? std::string("profile (solidFraction)") : str(s.phi)).c_str()
            << ", " << s.nCells << " cells ("
            << columnInput::meshNames[s.grading]
            << (richardson ? ", Richardson with 2N" : "") << "), pressure "
            << columnInput::pressureNames[s.pressure];
        if (s.lambda > 0)
        {
            Info<< ", base fluidity "
                << granularCore::baseFluidityName(s.base);
        }
        Info<< nl;
    }

    if (r.status == granularCore::columnStatus::noSteadyState)
    {
        Info<< "ngfColumn: " << r.message.c_str() << nl;
        Info<< "Nothing written." << endl;
        // UPstream::exit, not return: a plain return from main loses the
        // status in the exit handlers of Debian's OpenFOAM/MPI libraries
        UPstream::exit(2);
    }

    if (!quiet && r.status == granularCore::columnStatus::flowing)
    {
        const double sqrtGH = std::sqrt(s.g*s.H);
        Info<< nl << "      z/H   u/sqrt(gH)          G [1/s]      C_i   mu1bar" << nl;
        const int rows = 20;
        for (int k = rows; k >= 0; --k)
        {
            const label j = label(std::lround(double(k)*s.nCells/rows));
            std::ostringstream os;
            os.setf(std::ios::scientific);
            os.precision(4);
            os  << "    " << std::fixed << std::setprecision(3) << r.z(j)/s.H
                << "   " << std::scientific << std::setprecision(4)
                << r.u(j)/sqrtGH << "   " << r.G(j)
                << "   " << std::fixed << std::setprecision(3) << r.Ci(j)
                << "   " << r.mu1(j);
            Info<< os.str().c_str() << nl;
        }
        Info<< nl;
    }
    Info<< "ngfColumn: " << r.message.c_str() << nl;
    Info<< "Solve time: " << medianUs << " us (median of " << us.size()
        << " solves, in-process)" << nl;

    if (!args.found("noWrite"))
    {
        const fileName outDir
        (
            caseDir/args.getOrDefault<fileName>("output", "postProcessing/ngfColumn")
        );
        mkDir(outDir);

        ngfColumn::metadata meta
        {
            {"producer", "ngfColumn (rockIceFoam)"},
            {"case", caseDir},
            {"granularProperties", propsFile},
            {"columnDict", columnFile},
            {"rheology", props.rheology()},
            {"mixture", granularProperties::mixtureTypeNames[props.mixture()]},
            {"lambda", str(s.lambda)},
            {"theta_deg", str(s.theta*180/M_PI)},
            {"H", str(s.H)},
            {"g", str(s.g)},
            {"phi", phiProfile ? std::string("solidFraction profile") : str(s.phi)},
            {"mixtureWeights", columnInput::weightNames[mixture.weights()]},
            {"nCells", std::to_string(s.nCells)},
            {
                "richardson",
                richardson
              ? "extrapolation of " + std::to_string(s.nCells) + " and "
              + std::to_string(2*s.nCells) + " cells"
              : std::string("no")
            },
            {"mesh", columnInput::meshNames[s.grading]},
            {"pressure", columnInput::pressureNames[s.pressure]},
            {"baseFluidity", granularCore::baseFluidityName(s.base)},
            {"status", r.message},
            {"solveTime_us", str(medianUs)}
        };
        const ngfColumn::profileTable table(r, s.H, s.g);
        std::string error;
        for (const char* ext : {"csv", "h5"})
        {
            const std::string path = outDir/(word("profile.") + ext);
            const bool ok =
                std::string(ext) == "csv"
              ? ngfColumn::writeCSV(path, table, meta, error)
              : ngfColumn::writeHDF5(path, table, meta, error);
            if (!ok)
            {
                FatalErrorInFunction << error.c_str() << nl << exit(FatalError);
            }
            Info<< "Wrote " << path.c_str() << nl;
        }

        if (args.found("plot"))
        {
            const std::string py = getEnv("ROCKICE_PYTHON").empty()
              ? std::string("/usr/bin/python3") : std::string(getEnv("ROCKICE_PYTHON"));
            const fileName script
            (
                getEnv("ROCKICE_PROJECT")/"applications/utilities/ngfColumn/plotProfile.py"
            );
            const std::string png = outDir/"profile.png";
            const std::string cmd =
                "'" + py + "' '" + std::string(script) + "' '" + png + "' '"
              + std::string(outDir/"profile.csv") + ":ngfColumn' > /dev/null";
            if (!isFile(script) || std::system(cmd.c_str()) != 0)
            {
                FatalErrorInFunction
                    << "Plotting failed: " << cmd.c_str() << nl
                    << "    (is ROCKICE_PROJECT set? source etc/bashrc)" << nl
                    << exit(FatalError);
            }
            Info<< "Wrote " << png.c_str() << nl;
        }
    }

    Info<< "End" << endl;
    return 0;
}

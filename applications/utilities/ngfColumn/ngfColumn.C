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
    (Eqs. 6-9) of Cui et al. in milliseconds; see granularCore's
    inclinedColumn for the discretisation. Writes
    postProcessing/ngfColumn/profile.csv and profile.h5 (z, z/H, u,
    u/sqrt(gH), G, gammaDot, I, C_i, mu1bar, mu2bar, P).

    Outcomes: a flowing profile; a static layer (tan(theta) <= mu1bar
    everywhere: zero profile, a message, exit 0); no steady state
    (tan(theta) >= mu2bar somewhere: reported with the height, nothing
    written, exit 2). Bad input: FatalIOError naming the key and file.

    \verbatim
    // system/ngfColumnDict
    theta       16;          // slope [deg]; default: from constant/g
    H           0.1;         // layer thickness [m]
    nCells      400;
    mesh        uniform;     // uniform | surfaceGraded
    pressure    lithostatic; // lithostatic | localDensity (the paper's)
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
    // mixtureWeights concentration;  // contactProbability (Eqs. 2-5) |
    //                          // concentration: C_i law_ii + C_r law_rr
    //                          // (one species with concentration-weighted
    //                          // coefficients, as older rock-ice models)
    \endverbatim

Usage
    ngfColumn [-case dir] [-dict file] [-nCells N] [-lambda value]
              [-theta deg] [-output dir] [-noWrite] [-plot]
              [-benchmark repeats] [-quiet]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "UPstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "vector.H"
#include "granularProperties.H"
#include "inclinedColumn.H"
#include "inputError.H"
#include "columnOutput.H"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

using namespace Foam;

namespace
{

const Enum<granularCore::columnSettings::meshGrading> meshNames
({
    { granularCore::columnSettings::meshGrading::uniform, "uniform" },
    { granularCore::columnSettings::meshGrading::surface, "surfaceGraded" },
});

const Enum<granularCore::columnSettings::pressureModel> pressureNames
({
    { granularCore::columnSettings::pressureModel::lithostatic, "lithostatic" },
    { granularCore::columnSettings::pressureModel::localDensity, "localDensity" },
});


//- Read a dictionary file; FatalError naming the file when it is missing
dictionary readDictionary(const fileName& file)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open " << file << nl
            << exit(FatalError);
    }
    return dictionary(is);
}


//- Table 'z C_i' (whitespace or comma separated, '#' comments)
granularCore::concentrationProfile readTable
(
    const fileName& file,
    const dictionary& dict,
    double H,
    bool normalised
)
{
    std::ifstream is(file);
    if (!is)
    {
        FatalIOErrorInFunction(dict)
            << "Cannot open the concentration table " << file
            << " (entry file in " << dict.name() << ")" << nl
            << exit(FatalIOError);
    }
    std::vector<double> z, C;
    std::string line;
    int lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ls(line);
        std::string a, b, extra;
        if (!(ls >> a))
        {
            continue;   // blank or comment
        }
        double zv = 0, cv = 0;
        std::size_t pa = 0, pb = 0;
        bool ok = bool(ls >> b) && !(ls >> extra);
        try
        {
            ok = ok && ((zv = std::stod(a, &pa)), pa == a.size());
            ok = ok && ((cv = std::stod(b, &pb)), pb == b.size());
        }
        catch (const std::exception&)
        {
            ok = false;
        }
        if (!ok || !std::isfinite(zv) || !std::isfinite(cv))
        {
            FatalErrorInFunction
                << "Malformed concentration table " << file << " line "
                << lineNo << ": expected two finite numbers 'z C_i', got '"
                << line.c_str() << "'" << nl
                << exit(FatalError);
        }
        z.push_back(normalised ? zv*H : zv);
        C.push_back(cv);
    }
    return checkedInput(dict, [&]
    {
        return granularCore::concentrationProfile::table(z, C, file);
    });
}


const Enum<granularCore::mixtureRheology::weighting> weightNames
({
    { granularCore::mixtureRheology::weighting::contactProbability, "contactProbability" },
    { granularCore::mixtureRheology::weighting::concentration, "concentration" },
});


//- A profile in [0, 1] from a subdictionary: uniform | step | table
granularCore::concentrationProfile readProfile
(
    const dictionary& dict,
    const fileName& caseDir,
    double H
)
{
    const word type = dict.get<word>("type");
    const auto fraction = scalarMinMax(0, 1);

    if (type == "uniform")
    {
        return granularCore::concentrationProfile::uniform
        (
            dict.getCheck<scalar>("value", fraction)
        );
    }
    if (type == "step")
    {
        return granularCore::concentrationProfile::step
        (
            dict.getCheck<scalar>("zStep", scalarMinMax(0, H)),
            dict.getCheck<scalar>("below", fraction),
            dict.getCheck<scalar>("above", fraction)
        );
    }
    if (type == "table")
    {
        fileName file = dict.get<fileName>("file");
        file.expand();
        if (!file.isAbsolute())
        {
            file = caseDir/file;
        }
        return readTable
        (
            file, dict, H, dict.getOrDefault<bool>("normalised", false)
        );
    }

    FatalIOErrorInFunction(dict)
        << "Unknown concentration type " << type << " in " << dict.name()
        << nl << "    valid: uniform, step, table" << nl
        << exit(FatalIOError);
    return granularCore::concentrationProfile::uniform(0);
}


granularCore::concentrationProfile readConcentration
(
    const dictionary& columnDict,
    const granularProperties& props,
    const fileName& caseDir,
    double H
)
{
    if (!props.isMixture())
    {
        // One species: C_i is 0 (rock) or 1 (ice); no entry needed
        return granularCore::concentrationProfile::uniform
        (
            props.oneSpeciesConcentration()
        );
    }
    return readProfile(columnDict.subDict("concentration"), caseDir, H);
}


//- Slope and gravity: theta from the column dictionary, else from the
//  direction of constant/g (z is the layer normal)
void readSlope
(
    const dictionary& columnDict,
    const fileName& caseDir,
    double& theta,
    double& g
)
{
    g = 9.81;
    const fileName gFile(caseDir/"constant"/"g");
    const bool haveG = isFile(gFile);
    vector gVec(Zero);
    if (haveG)
    {
        const dictionary gDict(readDictionary(gFile));
        gVec = gDict.get<vector>("value");
        g = mag(gVec);
    }
    if (columnDict.found("theta"))
    {
        theta = columnDict.getCheck<scalar>
        (
            "theta", scalarMinMax(0, 90)
        )*M_PI/180;
    }
    else if (haveG && g > 0)
    {
        theta = std::acos(-gVec.z()/g);
    }
    else
    {
        FatalIOErrorInFunction(columnDict)
            << "Keyword theta is undefined in " << columnDict.name()
            << " and there is no " << gFile << " to take it from" << nl
            << exit(FatalIOError);
    }
    g = columnDict.getCheckOrDefault<scalar>("g", g, scalarMinMax::ge(VSMALL));
}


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

    argList args(argc, argv, false, false, false);

    const fileName caseDir = args.rootPath()/args.caseName();
    const fileName propsFile = caseDir/"constant"/"granularProperties";
    const fileName columnFile =
        args.found("dict")
      ? fileName(args["dict"])
      : fileName(caseDir/"system"/"ngfColumnDict");

    const dictionary propsDict(readDictionary(propsFile));
    const dictionary columnDict(readDictionary(columnFile));
    const granularProperties props(propsDict);

    granularCore::columnSettings s;
    readSlope(columnDict, caseDir, s.theta, s.g);
    if (args.found("theta"))
    {
        s.theta = args.get<scalar>("theta")*M_PI/180;
    }
    s.H = columnDict.getCheck<scalar>("H", scalarMinMax::ge(VSMALL));
    s.phi = props.phi();
    s.lambda = args.getOrDefault<scalar>("lambda", props.lambda());
    s.nCells = columnDict.getCheckOrDefault<label>("nCells", 400, labelMinMax(2, 100000000));
    if (args.found("nCells"))
    {
        s.nCells = args.get<label>("nCells");
    }
    s.grading = meshNames.getOrDefault("mesh", columnDict, s.grading);
    s.pressure = pressureNames.getOrDefault("pressure", columnDict, s.pressure);

    const granularCore::concentrationProfile C =
        readConcentration(columnDict, props, caseDir, s.H);

    // Optional study settings: phi(z) in the pressure, mixture weights
    std::unique_ptr<granularCore::concentrationProfile> phiProfile;
    if (columnDict.found("solidFraction"))
    {
        phiProfile.reset
        (
            new granularCore::concentrationProfile
            (
                readProfile(columnDict.subDict("solidFraction"), caseDir, s.H)
            )
        );
    }
    granularCore::mixtureRheology mixture(props.mixtureRheology());
    mixture.setWeights
    (
        weightNames.getOrDefault("mixtureWeights", columnDict, mixture.weights())
    );

    const granularCore::inclinedColumn column = checkedInput(columnDict, [&]
    {
        return granularCore::inclinedColumn(mixture, C, s, phiProfile.get());
    });

    // Solve (timed in-process; -benchmark repeats the solve)
    granularCore::columnResult r;
    const label repeats = args.getOrDefault<label>("benchmark", 1);
    std::vector<double> us;
    for (label k = 0; k < max(repeats, label(1)); ++k)
    {
        const auto t0 = std::chrono::steady_clock::now();
        column.solve(r);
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
            << meshNames[s.grading] << "), pressure "
            << pressureNames[s.pressure] << nl;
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
            {"rheology", granularProperties::rheologyTypeNames[props.rheology()]},
            {"mixture", granularProperties::mixtureTypeNames[props.mixture()]},
            {"lambda", str(s.lambda)},
            {"theta_deg", str(s.theta*180/M_PI)},
            {"H", str(s.H)},
            {"g", str(s.g)},
            {"phi", phiProfile ? std::string("solidFraction profile") : str(s.phi)},
            {"mixtureWeights", weightNames[mixture.weights()]},
            {"nCells", std::to_string(s.nCells)},
            {"mesh", meshNames[s.grading]},
            {"pressure", pressureNames[s.pressure]},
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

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

    Batch mode (-batch file): many columns solved in one process, written
    to one HDF5 file with one group per column (the datasets of
    profile.h5 and the column's inputs and outcome as string attributes;
    a column without a steady state has the attributes only). Every entry
    is checked, and every column set up and solved, before anything is
    written; the file is written under a temporary name and renamed when
    complete. Each entry of columns is one column, or a sweep: theta,
    lambda and nCells may be lists, and concentrations a dictionary of
    C_i(z) profiles; the entry then stands for every combination, in
    groups <entry>_<k> (k counts with nCells fastest, then lambda, theta
    and the profiles; the group's attributes give its values). Columns of
    one case, nCells and C_i(z) share one solver's tables across theta and
    lambda (granularCore::inclinedColumn); the results are those of the
    single runs.

    \verbatim
    // system/columnBatch (ngfColumn -batch system/columnBatch)
    output      "postProcessing/ngfColumn/batch.h5";  // optional (this
                                        // default), relative to the case
    columns
    {
        tutorial { }                    // this case as it is
        ladder
        {
            case    "../wellMixed";     // optional: another case folder,
                                        // relative to this case
            dict    "system/ngfColumnDict";  // optional (this default),
                                        // relative to that case
            nCells  (100 200 400);      // optional overrides, a value or a
            theta   (18 20);            // list: nCells [2, 1e8], theta
            lambda  0.4;                // (0, 90) deg, lambda >= 0
            concentrations              // optional: C_i(z) profiles (as
            {                           // concentration in ngfColumnDict;
                mixed { type uniform; value 0.5; }   // or one profile:
                layered { type step; zStep 0.05; below 0.3; above 0.95; }
            }                           // concentration { ... })
            richardson false;           // optional
        }
    }
    \endverbatim

    With -benchmark, every column is timed; -batch ignores -nCells,
    -lambda, -theta, -dict, -output and -plot (the batch file sets them).

Usage
    ngfColumn [-case dir] [-dict file] [-nCells N] [-lambda value]
              [-theta deg] [-output dir] [-noWrite] [-plot]
              [-benchmark repeats] [-quiet] [-richardson] [-batch file]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "UPstream.H"
#include "OSspecific.H"
#include "columnInput.H"
#include "inclinedColumn.H"
#include "richardsonColumn.H"
#include "inputError.H"
#include "columnOutput.H"

#include "IFstream.H"
#include "OStringStream.H"
#include "scalarList.H"
#include "wordList.H"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <tuple>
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



//- Overrides of the column dictionary: the command line's, or a batch
//  column's
struct overrides
{
    bool theta = false, lambda = false, nCells = false;
    double thetaDeg = 0, lambdaValue = 0;
    label nCellsValue = 0;

    //- A C_i(z) profile replacing the case's (null: the case's) and its
    //  name in the batch
    const dictionary* concentration = nullptr;
    word concentrationName;

    bool richardson = false;
};


//- One column: settings, profiles and solver from its input, and the
//  solution (not copied: the solvers reference the profiles)
struct columnRun
{
    granularCore::columnSettings s;
    std::unique_ptr<granularCore::concentrationProfile> C, phi;
    std::unique_ptr<granularCore::mixtureRheology> mixture;
    std::shared_ptr<const granularCore::inclinedColumn> column;

    //- column holds the tables of another column (of other theta, lambda)
    bool sharedTables = false;
    std::unique_ptr<granularCore::richardsonColumn> extrapolated;
    bool richardson = false;
    granularCore::columnResult r, rCoarse, rFine;

    //- Median solve time over the repeats [us], and (with repeats > 1)
    //  the median of a new solver's set-up (its tables) and solve
    double solveUs = 0, setupSolveUs = -1;
    label repeats = 1;
};


//- Set up c from its input and overrides; tables (optional): a column of
//  the same case, mesh and C_i(z) (of any theta, lambda of the same model)
//  whose tables c may share unless it extrapolates
void setUp
(
    columnRun& c,
    const columnInput& input,
    const overrides& o,
    const std::shared_ptr<const granularCore::inclinedColumn>& tables = nullptr
)
{
    const dictionary& columnDict = input.columnDict();

    c.s = input.settings(400, 100000000, true);
    if (o.theta)
    {
        c.s.theta = o.thetaDeg*M_PI/180;
    }
    if (o.lambda)
    {
        c.s.lambda = o.lambdaValue;
    }
    if (o.nCells)
    {
        c.s.nCells = o.nCellsValue;
    }

    c.C.reset
    (
        new granularCore::concentrationProfile
        (
            o.concentration
          ? input.profile(*o.concentration, c.s.H)
          : input.concentration(c.s.H)
        )
    );

    // Optional study settings: phi(z) in the pressure, mixture weights
    if (columnDict.found("solidFraction"))
    {
        c.phi.reset
        (
            new granularCore::concentrationProfile
            (
                input.profile(columnDict.subDict("solidFraction"), c.s.H)
            )
        );
    }
    c.mixture.reset(new granularCore::mixtureRheology(input.mixtureRheology()));

    // Richardson extrapolation of N and 2N (dictionary switch or override;
    // a non-boolean entry is a FatalIOError naming the key and the file)
    c.richardson =
        o.richardson
     || columnDict.getOrDefault<bool>("richardson", false);

    if (tables && !c.richardson)
    {
        c.column = tables;
        c.sharedTables = true;
    }
    else
    {
        c.column.reset
        (
            checkedInput(columnDict, [&]
            {
                return new granularCore::inclinedColumn
                (
                    *c.mixture, *c.C, c.s, c.phi.get()
                );
            })
        );
    }
    if (c.richardson)
    {
        c.extrapolated.reset
        (
            checkedInput(columnDict, [&]
            {
                return new granularCore::richardsonColumn
                (
                    *c.mixture, *c.C, c.s, c.phi.get()
                );
            })
        );
    }
}


double median(std::vector<double>& v)
{
    std::sort(v.begin(), v.end());
    return v[v.size()/2];
}


//- Solve (timed in-process; repeats > 1 repeats the solve, and also times
//  a new solver's set-up with its solve; with Richardson, both solves and
//  the extrapolation)
void solve(columnRun& c, label repeats)
{
    using clock = std::chrono::steady_clock;
    c.repeats = max(repeats, label(1));
    std::vector<double> us;
    for (label k = 0; k < c.repeats; ++k)
    {
        const auto t0 = clock::now();
        if (c.extrapolated)
        {
            c.extrapolated->solve(c.r, c.rCoarse, c.rFine);
        }
        else if (c.sharedTables)
        {
            c.column->solve(c.r, c.s.theta, c.s.lambda);
        }
        else
        {
            c.column->solve(c.r);
        }
        const auto t1 = clock::now();
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    c.solveUs = median(us);

    if (c.repeats > 1)
    {
        granularCore::columnResult r, rCoarse, rFine;
        us.clear();
        for (label k = 0; k < c.repeats; ++k)
        {
            const auto t0 = clock::now();
            if (c.extrapolated)
            {
                granularCore::richardsonColumn(*c.mixture, *c.C, c.s, c.phi.get())
                    .solve(r, rCoarse, rFine);
            }
            else
            {
                granularCore::inclinedColumn(*c.mixture, *c.C, c.s, c.phi.get())
                    .solve(r);
            }
            const auto t1 = clock::now();
            us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        }
        c.setupSolveUs = median(us);
    }
}


//- The run's inputs and outcome, as written with the profile
ngfColumn::metadata columnMetadata(const columnRun& c, const columnInput& input)
{
    const granularProperties& props = input.props();
    const granularCore::columnSettings& s = c.s;
    ngfColumn::metadata meta
    {
        {"producer", "ngfColumn (rockIceFoam)"},
        {"case", input.caseDir()},
        {"granularProperties", input.propsFile()},
        {"columnDict", input.columnFile()},
        {"rheology", props.rheology()},
        {"mixture", granularProperties::mixtureTypeNames[props.mixture()]},
        {"lambda", str(s.lambda)},
        {"theta_deg", str(s.theta*180/M_PI)},
        {"H", str(s.H)},
        {"g", str(s.g)},
        {"phi", c.phi ? std::string("solidFraction profile") : str(s.phi)},
        {"mixtureWeights", columnInput::weightNames[c.mixture->weights()]},
        {"nCells", std::to_string(s.nCells)},
        {
            "richardson",
            c.richardson
          ? "extrapolation of " + std::to_string(s.nCells) + " and "
          + std::to_string(2*s.nCells) + " cells"
          : std::string("no")
        },
        {"mesh", columnInput::meshNames[s.grading]},
        {"pressure", columnInput::pressureNames[s.pressure]},
        {"baseFluidity", granularCore::baseFluidityName(s.base)},
        {"status", c.r.message},
        {"solveTime_us", str(c.solveUs)}
    };
    if (c.setupSolveUs >= 0)
    {
        meta.push_back({"setupSolveTime_us", str(c.setupSolveUs)});
    }
    return meta;
}


//- Unknown keywords of dict are a FatalIOError naming them and the file
void checkKeys(const dictionary& dict, const wordList& valid)
{
    for (const word& key : dict.toc())
    {
        if (!valid.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword " << key << " in " << dict.name()
                << "; valid: " << valid << nl
                << exit(FatalIOError);
        }
    }
}


//- The values of key in dict, a number or a list of numbers (empty when
//  key is absent); each must pass ok, else a FatalIOError naming key, the
//  value and the file
template<class Check>
scalarList values
(
    const dictionary& dict,
    const word& key,
    Check ok,
    const char* valid
)
{
    scalarList v;
    if (!dict.found(key))
    {
        return v;
    }
    ITstream& is = dict.lookup(key);
    token t(is);
    if (t.isNumber())
    {
        v = scalarList(1, t.number());
    }
    else
    {
        is.rewind();
        is >> v;
    }
    dict.checkITstream(is, key);
    if (v.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " in " << dict.name() << " is an empty list"
            << nl << exit(FatalIOError);
    }
    for (const scalar x : v)
    {
        if (!ok(x))
        {
            FatalIOErrorInFunction(dict)
                << "Entry " << key << " = " << x << " in " << dict.name()
                << " is out of range: " << valid << nl
                << exit(FatalIOError);
        }
    }
    return v;
}


//- A path of the batch dictionary, relative to dir unless absolute
fileName resolved(fileName f, const fileName& dir)
{
    f.expand();
    return f.isAbsolute() ? f : dir/f;
}


//- -batch: the columns of the batch dictionary, solved in this process and
//  written to one HDF5 file
int runBatch(const argList& args)
{
    const fileName caseDir = args.rootPath()/args.caseName();
    const fileName batchFile = resolved(args["batch"], caseDir);
    const dictionary batch(columnInput::readDictionary(batchFile));
    checkKeys(batch, {"output", "columns"});
    const fileName output = resolved
    (
        batch.getOrDefault<fileName>
        (
            "output", "postProcessing/ngfColumn/batch.h5"
        ),
        caseDir
    );
    const dictionary& columns = batch.subDict("columns");
    const label repeats = args.getOrDefault<label>("benchmark", 1);
    const bool quiet = args.found("quiet");

    // Every entry checked and expanded before any column is solved
    struct batchColumn
    {
        std::string group;
        fileName caseDir, columnFile;
        overrides o;
    };
    std::vector<batchColumn> list;
    for (const word& name : columns.toc())
    {
        if (!columns.isDict(name))
        {
            FatalIOErrorInFunction(columns)
                << "Entry " << name << " of columns in " << batchFile
                << " is not a dictionary" << nl << exit(FatalIOError);
        }
        const dictionary& e = columns.subDict(name);
        checkKeys
        (
            e,
            {
                "case", "dict", "theta", "lambda", "nCells",
                "concentration", "concentrations", "richardson"
            }
        );
        batchColumn b;
        b.caseDir =
            e.found("case")
          ? resolved(e.get<fileName>("case"), caseDir)
          : caseDir;
        b.columnFile = resolved
        (
            e.getOrDefault<fileName>("dict", "system/ngfColumnDict"),
            b.caseDir
        );
        b.o.richardson = e.getOrDefault<bool>("richardson", false);

        const scalarList thetas = values
        (
            e, "theta", [](scalar x) { return x > 0 && x < 90; }, "(0, 90) deg"
        );
        const scalarList lambdas = values
        (
            e, "lambda", [](scalar x) { return x >= 0; }, ">= 0"
        );
        const scalarList nCells = values
        (
            e, "nCells",
            [](scalar x) { return x >= 2 && x <= 1e8 && x == std::round(x); },
            "an integer in [2, 1e8]"
        );
        if (e.found("concentration") && e.found("concentrations"))
        {
            FatalIOErrorInFunction(e)
                << "Both concentration and concentrations in " << e.name()
                << "; give one" << nl << exit(FatalIOError);
        }
        std::vector<std::pair<word, const dictionary*>> profiles;
        if (e.found("concentration"))
        {
            profiles.push_back({word::null, &e.subDict("concentration")});
        }
        if (e.found("concentrations"))
        {
            const dictionary& cs = e.subDict("concentrations");
            for (const word& cname : cs.toc())
            {
                if (!cs.isDict(cname))
                {
                    FatalIOErrorInFunction(cs)
                        << "Entry " << cname << " of concentrations in "
                        << cs.name() << " is not a dictionary" << nl
                        << exit(FatalIOError);
                }
                profiles.push_back({cname, &cs.subDict(cname)});
            }
            if (profiles.empty())
            {
                FatalIOErrorInFunction(cs)
                    << "Entry concentrations in " << e.name() << " is empty"
                    << nl << exit(FatalIOError);
            }
        }

        // Every combination; an absent override counts as one value
        const label nP = max(label(profiles.size()), label(1));
        const label nT = max(thetas.size(), label(1));
        const label nL = max(lambdas.size(), label(1));
        const label nN = max(nCells.size(), label(1));
        const label n = nP*nT*nL*nN;
        const int width = int(std::to_string(n - 1).size());
        for (label k = 0; k < n; ++k)
        {
            batchColumn c = b;
            const label iN = k % nN, iL = (k/nN) % nL;
            const label iT = (k/(nN*nL)) % nT, iP = k/(nN*nL*nT);
            if (nCells.size())
            {
                c.o.nCells = true;
                c.o.nCellsValue = label(nCells[iN]);
            }
            if (lambdas.size())
            {
                c.o.lambda = true;
                c.o.lambdaValue = lambdas[iL];
            }
            if (thetas.size())
            {
                c.o.theta = true;
                c.o.thetaDeg = thetas[iT];
            }
            if (profiles.size())
            {
                c.o.concentrationName = profiles[iP].first;
                c.o.concentration = profiles[iP].second;
            }
            std::ostringstream os;
            os << name;
            if (n > 1)
            {
                os << '_' << std::setw(width) << std::setfill('0') << k;
            }
            c.group = os.str();
            list.push_back(c);
        }
    }
    if (list.empty())
    {
        FatalIOErrorInFunction(columns)
            << "No columns in " << batchFile << nl << exit(FatalIOError);
    }

    // Set up and solve every column. The input of a case is read once; the
    // columns of one case, nCells and C_i(z) share one column's tables
    // across theta and lambda (of one model: local or NGF), kept until the
    // last column that uses them.
    const auto t0 = std::chrono::steady_clock::now();
    std::map<std::pair<std::string, std::string>, std::unique_ptr<columnInput>>
        inputs;
    using tableKey =
        std::tuple<const columnInput*, label, const dictionary*, bool>;
    std::vector<const columnInput*> runInput;
    std::vector<tableKey> keys;
    std::vector<bool> canShare;
    std::map<tableKey, label> uses;
    for (const batchColumn& b : list)
    {
        std::unique_ptr<columnInput>& in = inputs[{b.caseDir, b.columnFile}];
        if (!in)
        {
            in.reset(new columnInput(b.caseDir, b.columnFile));
        }
        runInput.push_back(in.get());
        const double lambda = b.o.lambda ? b.o.lambdaValue : in->lambda();
        keys.emplace_back
        (
            in.get(), b.o.nCells ? b.o.nCellsValue : -1, b.o.concentration,
            lambda > 0
        );
        canShare.push_back
        (
            !b.o.richardson
         && !in->columnDict().getOrDefault<bool>("richardson", false)
        );
        if (canShare.back())
        {
            ++uses[keys.back()];
        }
    }

    std::map<tableKey, std::shared_ptr<const granularCore::inclinedColumn>>
        tables;
    std::vector<std::unique_ptr<columnRun>> runs;
    for (std::size_t k = 0; k < list.size(); ++k)
    {
        runs.emplace_back(new columnRun);
        columnRun& c = *runs.back();
        const columnInput& in = *runInput[k];
        if (canShare[k])
        {
            std::shared_ptr<const granularCore::inclinedColumn>& t =
                tables[keys[k]];
            setUp(c, in, list[k].o, t);
            t = c.column;
        }
        else
        {
            setUp(c, in, list[k].o);
        }
        checkedInput(in.columnDict(), [&]
        {
            solve(c, repeats);
            return 0;
        });

        // Keep the profile, not the solver's workspace (nor its tables,
        // once the last column that shares them is solved)
        if (canShare[k] && --uses[keys[k]] == 0)
        {
            tables.erase(keys[k]);
        }
        c.column.reset();
        c.extrapolated.reset();
        c.r.system = granularCore::tridiagonalSystem();
        c.r.coeffA.resize(0);
        c.r.coeffB.resize(0);
        c.rCoarse = granularCore::columnResult();
        c.rFine = granularCore::columnResult();
    }
    const double totalS = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();

    label nFlowing = 0, nStatic = 0, nNoSteady = 0;
    for (std::size_t k = 0; k < runs.size(); ++k)
    {
        const columnRun& c = *runs[k];
        switch (c.r.status)
        {
            case granularCore::columnStatus::flowing: ++nFlowing; break;
            case granularCore::columnStatus::staticLayer: ++nStatic; break;
            default: ++nNoSteady;
        }
        if (!quiet)
        {
            Info<< "    " << list[k].group.c_str() << ": "
                << c.r.message.c_str() << " (" << c.s.nCells << " cells, "
                << c.solveUs << " us)" << nl;
        }
    }
    Info<< "ngfColumn -batch: " << label(runs.size()) << " columns ("
        << nFlowing << " flowing, " << nStatic << " static, " << nNoSteady
        << " without a steady state) in " << totalS
        << " s (input, set-up, solves and timing)" << nl;

    if (!args.found("noWrite"))
    {
        mkDir(output.path());
        std::vector<std::unique_ptr<ngfColumn::profileTable>> tables;
        std::vector<ngfColumn::batchGroup> groups;
        for (std::size_t k = 0; k < runs.size(); ++k)
        {
            const columnRun& c = *runs[k];
            ngfColumn::metadata meta = columnMetadata(c, *runInput[k]);
            meta.push_back({"group", list[k].group});
            if (list[k].o.concentration)
            {
                OStringStream os;
                list[k].o.concentration->write(os, false);
                meta.push_back
                (
                    {"concentrationName", list[k].o.concentrationName}
                );
                meta.push_back({"concentration", os.str()});
            }
            const bool profile =
                c.r.status != granularCore::columnStatus::noSteadyState;
            tables.emplace_back
            (
                profile
              ? new ngfColumn::profileTable(c.r, c.s.H, c.s.g)
              : nullptr
            );
            groups.push_back({list[k].group, tables.back().get(), meta});
        }
        const ngfColumn::metadata rootMeta
        {
            {"producer", "ngfColumn -batch (rockIceFoam)"},
            {"batch", batchFile},
            {"case", caseDir},
            {"columns", std::to_string(runs.size())},
            {"benchmarkRepeats", std::to_string(repeats)}
        };
        std::string error;
        if (!ngfColumn::writeBatchHDF5(output, groups, rootMeta, error))
        {
            FatalErrorInFunction << error.c_str() << nl << exit(FatalError);
        }
        Info<< "Wrote " << output.c_str() << nl;
    }
    Info<< "End" << endl;
    return 0;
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

    argList::addOption
    (
        "batch", "file",
        "Solve the columns of a batch dictionary (relative to the case)"
        " in this process and write them to one HDF5 file"
    );

    argList args(argc, argv, false, false, false);

    if (args.found("batch"))
    {
        return runBatch(args);
    }

    const columnInput input(args, "ngfColumnDict");
    const fileName& caseDir = input.caseDir();
    const granularProperties& props = input.props();

    overrides o;
    o.theta = args.found("theta");
    o.thetaDeg = args.getOrDefault<scalar>("theta", 0);
    o.lambda = args.found("lambda");
    o.lambdaValue = args.getOrDefault<scalar>("lambda", 0);
    o.nCells = args.found("nCells");
    o.nCellsValue = args.getOrDefault<label>("nCells", 0);
    o.richardson = args.found("richardson");

    columnRun c;
    setUp(c, input, o);
    solve(c, args.getOrDefault<label>("benchmark", 1));
    const granularCore::columnSettings& s = c.s;
    const granularCore::columnResult& r = c.r;
    const bool richardson = c.richardson;
    const double medianUs = c.solveUs;

    const bool quiet = args.found("quiet");
    if (!quiet)
    {
        props.writeSummary(Info);
        Info<< "Column: theta = " << s.theta*180/M_PI << " deg, H = " << s.H
            << " m, phi = "
            << (c.phi ? std::string("profile (solidFraction)") : str(s.phi)).c_str()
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
    Info<< "Solve time: " << medianUs << " us (median of " << c.repeats
        << " solves, in-process)" << nl;
    if (c.setupSolveUs >= 0)
    {
        Info<< "Set-up and solve time: " << c.setupSolveUs
            << " us (median of " << c.repeats << ", a new solver each)" << nl;
    }

    if (!args.found("noWrite"))
    {
        const fileName outDir
        (
            caseDir/args.getOrDefault<fileName>("output", "postProcessing/ngfColumn")
        );
        mkDir(outDir);

        const ngfColumn::metadata meta = columnMetadata(c, input);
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

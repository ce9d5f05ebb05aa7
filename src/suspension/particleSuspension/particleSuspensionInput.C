/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Description
    constant/suspensionProperties -> dem::System, with OpenFOAM-style input
    checking: every dictionary lists its allowed keywords, and libdem's
    InputError (which names the parameter and value) is re-thrown as a
    FatalIOError on the dictionary it came from, so the message names the
    file, the keyword path and the value.

\*---------------------------------------------------------------------------*/

#include "particleSuspension.H"
#include "checkKeywords.H"
#include "particleRow.H"
#include "IFstream.H"
#include "wordRes.H"

#include <cmath>
#include <sstream>
#include <vector>

#include "dem/System.hpp"
#include "dem/Errors.hpp"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{

//- A positive scalar entry
static scalar readPositive(const dictionary& dict, const word& key)
{
    const scalar v = dict.get<scalar>(key);
    if (!(v > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " = " << v
            << " must be > 0" << exit(FatalIOError);
    }
    return v;
}


static dem::Vec3 toVec3(const vector& v)
{
    return dem::Vec3(v.x(), v.y(), v.z());
}


//- One contact sub-model: 'model NAME;' plus coefficients (numbers) and
//  options (words). Every category must be given: a left-out 'tangential'
//  used to give frictionless contacts without a word, so there is no
//  default for physics ('model none;' says none).
static dem::SubModelSpec readSubModel
(
    const dictionary& lawDict,
    const word& category
)
{
    dem::SubModelSpec spec;
    const entry* ePtr = lawDict.findEntry(category, keyType::LITERAL);
    if (!ePtr || !ePtr->isDict())
    {
        FatalIOErrorInFunction(lawDict)
            << "Sub-model '" << category << "' "
            << (ePtr ? "is not a dictionary" : "is missing") << " in "
            << lawDict.name() << nl
            << "    Name every contact sub-model explicitly (normal, damping,"
            << " tangential, lubrication), e.g. '" << category
            << " { model none; }' for none" << exit(FatalIOError);
    }
    const dictionary& d = ePtr->dict();
    if (!d.found("model", keyType::LITERAL))
    {
        FatalIOErrorInFunction(d)
            << "Entry 'model' is missing in " << d.name()
            << " (give 'model none;' for none)" << exit(FatalIOError);
    }
    spec.name = d.get<word>("model");
    for (const entry& e : d)
    {
        if (e.keyword() == "model")
        {
            continue;
        }
        if (e.isDict())
        {
            FatalIOErrorInFunction(d)
                << "Entry '" << e.keyword() << "' in " << d.name()
                << " is a dictionary; expected a number or a word"
                << exit(FatalIOError);
        }
        ITstream& is = e.stream();
        const token& t = is[0];
        if (t.isNumber())
        {
            spec.coeffs[e.keyword()] = t.number();
        }
        else if
        (
            t.isWord()
         && wordRe("[+-]?(nan|inf|infinity)", wordRe::ICASE).match(t.wordToken())
        )
        {
            // OpenFOAM reads nan/inf as words: say what they are, not
            // "unknown option"
            FatalIOErrorInFunction(d)
                << "Entry '" << e.keyword() << "' in " << d.name() << " = "
                << t.wordToken() << " is not a finite number"
                << exit(FatalIOError);
        }
        else if (t.isWord() || t.isString())
        {
            spec.options[e.keyword()] =
                t.isWord() ? std::string(t.wordToken()) : std::string(t.stringToken());
        }
        else
        {
            FatalIOErrorInFunction(d)
                << "Entry '" << e.keyword() << "' in " << d.name()
                << " must be a number or a word" << exit(FatalIOError);
        }
    }
    return spec;
}


//- Particle list: inline '(x y z r)' rows or a file of 'x y z r [rho]' rows
static List<particleRow> readParticleRows
(
    const dictionary& pDict,
    const fileName& constantDir,
    const scalar defaultDensity
)
{
    List<particleRow> rows;
    const bool haveList = pDict.found("list");
    const bool haveFile = pDict.found("file");
    if (haveList == haveFile)
    {
        FatalIOErrorInFunction(pDict)
            << "Give exactly one of 'list' (rows of x y z radius) or 'file'"
            << " in " << pDict.name() << exit(FatalIOError);
    }

    if (haveList)
    {
        const List<FixedList<scalar, 4>> list
        (
            pDict.get<List<FixedList<scalar, 4>>>("list")
        );
        rows.setSize(list.size());
        forAll(list, i)
        {
            rows[i] =
                {point(list[i][0], list[i][1], list[i][2]), list[i][3], defaultDensity};
            if (!(rows[i].radius > 0))
            {
                FatalIOErrorInFunction(pDict)
                    << "Entry 'list' in " << pDict.name() << ": radius of row "
                    << i << " = " << rows[i].radius << " must be > 0"
                    << exit(FatalIOError);
            }
        }
        return rows;
    }

    fileName path(pDict.get<fileName>("file"));
    path.expand();
    if (!path.isAbsolute())
    {
        path = constantDir/path;
    }
    IFstream is(path);
    if (!is.good())
    {
        FatalIOErrorInFunction(pDict)
            << "Cannot open particle file '" << path << "' (entry 'file' in "
            << pDict.name() << ")" << exit(FatalIOError);
    }

    // Plain text: '#' comments, 4 or 5 numbers per row
    DynamicList<particleRow> buf;
    string line;
    label lineNo = 0;
    while (is.getLine(line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != string::npos) line.resize(hash);
        std::istringstream ls(line);
        std::vector<double> v;
        double x;
        while (ls >> x) v.push_back(x);
        if (!ls.eof())
        {
            FatalIOErrorInFunction(pDict)
                << "Particle file '" << path << "' line " << lineNo
                << ": not a number in '" << line.c_str() << "'"
                << exit(FatalIOError);
        }
        if (v.empty()) continue;
        if (v.size() != 4 && v.size() != 5)
        {
            FatalIOErrorInFunction(pDict)
                << "Particle file '" << path << "' line " << lineNo
                << ": expected 'x y z radius [density]', got " << label(v.size())
                << " numbers" << exit(FatalIOError);
        }
        const particleRow row
        {
            point(v[0], v[1], v[2]), v[3], v.size() == 5 ? v[4] : defaultDensity
        };
        // here, with the line: a negative radius would otherwise first show
        // as a derived lubrication length (zetaMin from the mean radius)
        if
        (
            !(row.radius > 0) || !(row.density > 0)
         || !std::isfinite(row.radius) || !std::isfinite(row.density)
        )
        {
            FatalIOErrorInFunction(pDict)
                << "Particle file '" << path << "' line " << lineNo
                << ": radius " << row.radius << " and density " << row.density
                << " must be > 0 and finite" << exit(FatalIOError);
        }
        buf.append(row);
    }
    rows.transfer(buf);
    return rows;
}


//- Mean radius of all particles (grouped = nullptr) or of those that are
//  members of no rigid group (all particles when there are no groups)
static scalar meanRadius
(
    const List<particleRow>& rows,
    const boolList* grouped = nullptr
)
{
    scalar sum = 0;
    label n = 0;
    forAll(rows, i)
    {
        if (!grouped || !(*grouped)[i]) { sum += rows[i].radius; ++n; }
    }
    return n ? sum/n : 0;
}


//- Which rows are members of a rigid group (as listed; checked later)
static boolList groupMembership
(
    const dictionary& dict,
    const label nRows
)
{
    boolList grouped(nRows, false);
    if (const dictionary* gDict = dict.findDict("rigidGroups"))
    {
        for (const entry& e : *gDict)
        {
            if (!e.isDict()) continue;
            for (const label m : e.dict().getOrDefault<labelList>("members", labelList()))
            {
                if (m >= 0 && m < nRows) grouped[m] = true;
            }
        }
    }
    return grouped;
}


static dem::AxisMode readAxisMode(const dictionary& d, const word& w)
{
    if (w == "prescribed") return dem::AxisMode::Prescribed;
    if (w == "free") return dem::AxisMode::Free;
    if (w == "fixed") return dem::AxisMode::Fixed;
    FatalIOErrorInFunction(d)
        << "Entry 'axes' in " << d.name() << ": '" << w
        << "' is not one of (prescribed free fixed)" << exit(FatalIOError);
    return dem::AxisMode::Fixed;
}



//- The contact law as given: one sub-model per category
static dem::ContactLawSpec readContactLaw(const dictionary& lawDict)
{
    checkKeywords(lawDict, {"normal", "damping", "tangential", "lubrication"});
    dem::ContactLawSpec law;
    law.normal = readSubModel(lawDict, "normal");
    law.damping = readSubModel(lawDict, "damping");
    law.tangential = readSubModel(lawDict, "tangential");
    law.lubrication = readSubModel(lawDict, "lubrication");
    return law;
}


//- The optional 'dem' dictionary
static dem::SystemOptions readDemOptions(const dictionary& dict)
{
    dem::SystemOptions opt;
    const dictionary* dd = dict.findDict("dem");
    if (!dd)
    {
        return opt;
    }
    checkKeywords
    (
        *dd,
        {"substepsPerCollision", "dt", "skin", "referenceSpeed",
         "overlapTolerance", "implicitPreconditioner"}
    );
    // the implicit lubrication/drag solve's preconditioner (doc/dem.md,
    // "Cost"): gaussSeidel halves the iterations of a viscous packing
    const word preconditioner =
        dd->getOrDefault<word>("implicitPreconditioner", "blockJacobi");
    if (preconditioner == "gaussSeidel")
    {
        opt.implicitPreconditioner = dem::ImplicitPreconditioner::GaussSeidel;
    }
    else if (preconditioner != "blockJacobi")
    {
        FatalIOErrorInFunction(*dd)
            << "Entry 'implicitPreconditioner' in " << dd->name() << " = "
            << preconditioner << " is not one of blockJacobi, gaussSeidel"
            << exit(FatalIOError);
    }
    opt.substepsPerCollision =
        dd->getOrDefault<label>("substepsPerCollision", opt.substepsPerCollision);
    if (opt.substepsPerCollision < dem::System::minSubstepsPerCollision)
    {
        FatalIOErrorInFunction(*dd)
            << "Entry 'substepsPerCollision' in " << dd->name() << " = "
            << opt.substepsPerCollision << " must be >= "
            << dem::System::minSubstepsPerCollision
            << " (DEM sub-steps per collision time; fewer do not"
            << " resolve a contact)" << exit(FatalIOError);
    }
    // checked here, not in libdem, so that the message names this
    // dictionary (0 = automatic for dt, skin and referenceSpeed)
    auto nonNegative = [dd](const word& key, const scalar def)
    {
        const scalar v = dd->getOrDefault<scalar>(key, def);
        if (!(v >= 0))
        {
            FatalIOErrorInFunction(*dd)
                << "Entry '" << key << "' in " << dd->name() << " = " << v
                << " must be >= 0" << exit(FatalIOError);
        }
        return v;
    };
    opt.dt = nonNegative("dt", 0);
    opt.skin = nonNegative("skin", 0);
    opt.referenceSpeed = nonNegative("referenceSpeed", 0);
    opt.overlapTolerance = nonNegative("overlapTolerance", opt.overlapTolerance);
    if (!(opt.overlapTolerance > 0))
    {
        FatalIOErrorInFunction(*dd)
            << "Entry 'overlapTolerance' in " << dd->name() << " = "
            << opt.overlapTolerance << " must be > 0" << exit(FatalIOError);
    }
    return opt;
}


//- Where the particles came from, for the messages
static string particleSource(const dictionary& pDict)
{
    return
        pDict.found("file")
      ? "particle file '" + pDict.get<fileName>("file") + "' (entry 'file' in "
        + pDict.name() + ")"
      : "entry 'list' in " + pDict.name();
}

} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleSuspension::buildSystem(const scalar nu)
{
    const dictionary& dict = dict_;
    checkKeywords
    (
        dict,
        {"rhoFluid", "gravity", "particles", "rigidGroups", "contactLaw", "dem", "output",
         "immersedBoundary", "shearCell", "reseedParticles"}
    );
    rhoFluid_ = readPositive(dict, "rhoFluid");
    etaFluid_ = rhoFluid_*nu;

    const dictionary& lawDict = dict.subDict("contactLaw");
    const dem::ContactLawSpec lawSpec(readContactLaw(lawDict));

    // Particles (before the law: lengths relative to the radii need them)
    const dictionary& pDict = dict.subDict("particles");
    checkKeywords(pDict, {"density", "list", "file", "velocity"});
    const scalar rhoP = readPositive(pDict, "density");
    const List<particleRow> rows
    (
        readParticleRows(pDict, mesh_.time().constant(), rhoP)
    );

    // What the fluid side knows; the sub-models take what they need
    // (fluid-dependent coefficients the user need not repeat, lengths in
    // grid cells or radii: doc/dem.md)
    dem::FluidContext fluid;
    fluid.dynamicViscosity = etaFluid_;
    fluid.density = rhoFluid_;
    fluid.kinematicViscosity = nu;
    fluid.cellSize = ib_.cellSize();
    fluid.meanRadius = meanRadius(rows);
    const boolList grouped(groupMembership(dict, rows.size()));
    fluid.mobileMeanRadius = meanRadius(rows, &grouped);
    fluid.timeStep = mesh_.time().deltaTValue();
    fluid.explicitCoupling = ib_.coupling() == "explicit";

    dem::SystemOptions opt(readDemOptions(dict));
    opt.gravity = toVec3(dict.getOrDefault<vector>("gravity", Zero));
    opt.fluidDensity = rhoFluid_;
    // The rheometry takes the stress from the plates' forces by kind (the
    // rigid groups' sums); libdem's per-sub-step stress sums r (x) f are
    // read by nothing here and cost a pass per pair and sub-step
    opt.computeStress = false;

    // The DEM box is the mesh's box, periodic where the mesh is
    const periodicImages& per = ib_.periodic();
    const boundBox& bb = per.bounds();
    const dem::Box box
    (
        toVec3(bb.min()), toVec3(bb.max()),
        {{per.periodic()[0], per.periodic()[1], per.periodic()[2]}}
    );

    try
    {
        dem_.reset(new dem::System(box, dem::ContactLaw(lawSpec, fluid), opt));
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(lawDict)
            << "Invalid contact law in " << lawDict.name() << ":" << nl
            << "    " << err.what() << exit(FatalIOError);
    }

    addParticles(pDict, rows);
    addRigidGroups(rows.size());
    addMeshWalls();
    initialiseSystem(pDict);
    checkResolution(pDict);

    Info<< "particleSuspension: " << rows.size() << " particles, "
        << dem_->walls().size() << " walls, " << dem_->groups().size()
        << " rigid groups; contact law " << dem_->law().describe().c_str() << nl
        << "    rho_f = " << rhoFluid_ << " kg/m^3, eta_f = " << etaFluid_
        << " Pa s, dt_DEM = " << dem_->dtDEM() << " s" << endl;
}


void Foam::particleSuspension::addParticles
(
    const dictionary& pDict,
    const UList<particleRow>& rows
)
{
    // Checked against the domain (periodic axes wrap)
    const periodicImages& per = ib_.periodic();
    const boundBox& bb = per.bounds();
    const vector U0(pDict.getOrDefault<vector>("velocity", Zero));
    const string source(particleSource(pDict));
    ids_.setSize(rows.size());
    forAll(rows, i)
    {
        point x(rows[i].centre);
        const scalar R = rows[i].radius;
        for (direction d = 0; d < 3; ++d)
        {
            if (!per.periodic()[d] && (x[d] - R < bb.min()[d] || x[d] + R > bb.max()[d]))
            {
                FatalIOErrorInFunction(pDict)
                    << "Particle " << i << " at " << x << " with radius " << R
                    << " (" << source.c_str() << ") is not inside the domain "
                    << bb << " along " << vector::componentNames[d]
                    << exit(FatalIOError);
            }
        }
        x = per.wrap(x);
        dem::ParticleSpec s;
        s.position = toVec3(x);
        s.velocity = toVec3(U0);
        s.radius = R;
        s.density = rows[i].density;
        try
        {
            dem_->addParticle(s);
        }
        catch (const std::exception& err)
        {
            FatalIOErrorInFunction(pDict)
                << "Invalid particle " << i << " in " << source.c_str() << ": "
                << err.what() << exit(FatalIOError);
        }
        ids_[i] = i;
    }
}


void Foam::particleSuspension::addRigidGroups(const label nParticles)
{
    // Plates, fixed spheres
    const dictionary* gDict = dict_.findDict("rigidGroups");
    if (!gDict)
    {
        return;
    }
    for (const entry& e : *gDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(*gDict)
                << "Entry '" << e.keyword() << "' in " << gDict->name()
                << " must be a dictionary" << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        checkKeywords(d, {"members", "axes", "velocity", "load"});
        dem::RigidGroupSpec spec;
        spec.name = e.keyword();
        for (const label m : d.get<labelList>("members"))
        {
            if (m < 0 || m >= nParticles)
            {
                FatalIOErrorInFunction(d)
                    << "Entry 'members' in " << d.name() << ": particle "
                    << m << " does not exist (0.." << nParticles - 1 << ")"
                    << exit(FatalIOError);
            }
            spec.members.push_back(m);
        }
        const wordList axes(d.getOrDefault<wordList>("axes", {"fixed", "fixed", "fixed"}));
        if (axes.size() != 3)
        {
            FatalIOErrorInFunction(d)
                << "Entry 'axes' in " << d.name() << " needs 3 words (x y z)"
                << exit(FatalIOError);
        }
        for (label a = 0; a < 3; ++a) spec.axes[a] = readAxisMode(d, axes[a]);
        spec.velocity = toVec3(d.getOrDefault<vector>("velocity", Zero));
        spec.load = toVec3(d.getOrDefault<vector>("load", Zero));
        try
        {
            dem_->addRigidGroup(spec);
        }
        catch (const std::exception& err)
        {
            FatalIOErrorInFunction(d)
                << "Invalid rigid group in " << d.name() << ": " << err.what()
                << exit(FatalIOError);
        }
    }
}


void Foam::particleSuspension::checkResolution(const dictionary& pDict) const
{
    // The immersed boundary resolves a sphere on the mesh: its solid
    // fraction, forcing layer and interface penalty were calibrated and
    // validated at d/h = 6-20 (doc/immersedBoundary.md, "Validation status").
    // Below 2 cells across a sphere is not represented at all (the level
    // set covers a cell or two, the coupling's resistance tensor is
    // round-off: "Complex eigenvalues detected"); below 4 the drag errors
    // grow well beyond the validated few per cent.
    const dem::ParticleStore& P = dem_->particles();
    label smallest = -1;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (smallest < 0 || P.radius[i] < P.radius[smallest])
        {
            smallest = label(i);
        }
    }
    if (smallest < 0)
    {
        return;
    }
    const scalar d = 2*P.radius[smallest];
    const scalar dOverH = d/ib_.cellSize();
    const scalar errorBelow = 2, warnBelow = 4;
    if (dOverH < errorBelow)
    {
        FatalIOErrorInFunction(pDict)
            << "Invalid particle set-up in " << particleSource(pDict).c_str()
            << ": particle " << smallest << " (d = " << d << " m) spans d/h = "
            << dOverH << " cells of the mesh (h = " << ib_.cellSize() << " m);"
            << " the immersed boundary needs d/h >= " << errorBelow
            << " to represent a sphere (validated at d/h 6-20,"
            << " doc/immersedBoundary.md): refine the mesh" << exit(FatalIOError);
    }
    if (dOverH < warnBelow)
    {
        WarningInFunction
            << "Particle " << smallest << " (d = " << d << " m) spans only d/h = "
            << dOverH << " cells of the mesh (h = " << ib_.cellSize() << " m): the"
            << " immersed boundary is validated at d/h 6-20 (drag within a few"
            << " per cent, doc/immersedBoundary.md); expect larger errors"
            << endl;
    }
}


void Foam::particleSuspension::initialiseSystem(const dictionary& pDict)
{
    try
    {
        dem_->initialise();
    }
    catch (const std::exception& err)
    {
        // libdem's "option dt = ... exceeds the collision time" is about
        // the dem dictionary, not the particles
        const std::string what(err.what());
        if (what.compare(0, 7, "option ") == 0 && dict_.found("dem"))
        {
            FatalIOErrorInFunction(dict_.subDict("dem"))
                << "Invalid DEM set-up in " << dict_.subDict("dem").name()
                << ": " << what.c_str() << exit(FatalIOError);
        }
        FatalIOErrorInFunction(pDict)
            << "Invalid particle set-up in " << particleSource(pDict).c_str()
            << ": " << what.c_str() << exit(FatalIOError);
    }
}


// ************************************************************************* //

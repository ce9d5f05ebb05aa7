/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "shearCellRheometry.H"
#include "steadyStatistics.H"
#include "particleSuspension.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"
#include "IFstream.H"

#include "dem/System.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(shearCellRheometry, 0);
    addToRunTimeSelectionTable(functionObject, shearCellRheometry, dictionary);
}
}

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Volume of a sphere (centre y, radius r) between the planes y = a and b
double slabVolume(double y, double r, double a, double b)
{
    // volume of the part below the plane z (spherical cap, h = height)
    const auto below = [&](double z)
    {
        const double h = std::min(std::max(z - (y - r), 0.0), 2*r);
        return M_PI*h*h*(3*r - h)/3;
    };
    return below(b) - below(a);
}


//- Distance from the surfaces of the group's spheres to the nearest wall
//  facing down (normal -y) above them; GREAT when there is none
double gapToWallAbove(const dem::System& sys, const dem::RigidGroup& g)
{
    const dem::ParticleStore& P = sys.particles();
    double gap = Foam::GREAT;
    for (const dem::Wall& w : sys.walls())
    {
        if (w.normal.y() > -0.5) continue;
        for (const std::size_t i : g.members)
        {
            const double d = w.distance(P.x[i]);
            if (d > 0) gap = std::min(gap, d - P.radius[i]);
        }
    }
    return gap;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::shearCellRheometry::shearCellRheometry
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    interval_(1),
    alphaPhi_(0.1),
    haveWindow_(false),
    windowStart_(0),
    windowEnd_(GREAT),
    strain_(0),
    stopOnWallContact_(true),
    warnedWall_(false),
    columns_
    ({
        "time", "strain", "gap", "phi", "P_bottom", "P_top", "tau", "mu",
        "mu_n", "mu_t", "mu_lub", "mu_h", "J", "I", "St", "K_phi",
        "nRolling", "nSliding", "chi", "nRollingMM", "nSlidingMM",
        "P_wallBottom", "P_wallTop", "wallGap", "Uy_top"
    }),
    samples_(columns_.size())
{
    read(dict);
    if (Pstream::master())
    {
        readEarlierSamples();       // (the summary is the master's)
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::particleSuspension&
Foam::functionObjects::shearCellRheometry::suspension() const
{
    if (!mesh_.foundObject<particleSuspension>("particleSuspensionState"))
    {
        FatalErrorInFunction
            << name() << " (type shearCellRheometry) measures the particles"
            << " of a shear cell, but the case has none: "
            << mesh_.time().constant()/"suspensionProperties"
            << " is missing (without it suspensionFoam runs plain PIMPLE)."
            << " Add it, or remove the function object from system/controlDict"
            << exit(FatalError);
    }
    return mesh_.lookupObject<particleSuspension>("particleSuspensionState");
}


const Foam::shearCell&
Foam::functionObjects::shearCellRheometry::shearCellOf
(
    const particleSuspension& s
) const
{
    if (!s.shearCellPtr())
    {
        FatalErrorInFunction
            << name() << ": constant/suspensionProperties has no 'shearCell'"
            << " entry" << exit(FatalError);
    }
    return *s.shearCellPtr();
}


Foam::List<Foam::scalar>
Foam::functionObjects::shearCellRheometry::measure
(
    const particleSuspension& s
) const
{
    const shearCell& cell = shearCellOf(s);
    const dem::System& sys = cell.demSystem();
    const dem::ParticleStore& P = sys.particles();
    const label gb = cell.bottomPlate(), gt = cell.topPlate();

    const dem::Vec3& L = sys.box().length();
    const scalar A = L.x()*L.z();
    const scalar yb = cell.groupCentreY(gb), yt = cell.groupCentreY(gt);
    const scalar gap = yt - yb;

    // Imposed pressure: the top plate's load
    const scalar Pimp = cell.imposedPressure();

    // Packing fraction (seed paper definition)
    scalar Vmobile = 0, Vplates = 0, dMean = 0, rhoP = 0;
    label nMobile = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const scalar v = slabVolume(P.x[i].y(), P.radius[i], yb, yt);
        if (P.group[i] < 0)
        {
            Vmobile += v;
            dMean += 2*P.radius[i];
            rhoP += P.density[i];
            ++nMobile;
        }
        else
        {
            Vplates += v;
        }
    }
    dMean /= max(label(1), nMobile);
    rhoP /= max(label(1), nMobile);
    const scalar phi = Vmobile/(A*gap - Vplates);

    // Plate forces by kind, means over the sub-steps of the last step; the
    // kinds hold the particle-particle forces only, the walls' are apart
    const dem::GroupForces& Fb = cell.plateForces(gb);
    const dem::GroupForces& Ft = cell.plateForces(gt);
    const auto tauOf = [&](const dem::Vec3& b, const dem::Vec3& t)
    {
        return (b.x() - t.x())/(2*A);
    };
    const scalar tauN = tauOf(Fb.normal, Ft.normal);
    const scalar tauT = tauOf(Fb.tangential, Ft.tangential);
    const scalar tauL = tauOf(Fb.lubrication, Ft.lubrication);
    const scalar tauH = tauOf(Fb.external, Ft.external);
    const scalar tau = tauN + tauT + tauL + tauH;

    const dem::Vec3 fb = Fb.normal + Fb.tangential + Fb.lubrication + Fb.external;
    const dem::Vec3 ft = Ft.normal + Ft.tangential + Ft.lubrication + Ft.external;
    const scalar Pbottom = -fb.y()/A, Ptop = ft.y()/A;
    // wall on the plates, signed as a pressure: the bottom wall pushing the
    // bottom plate up, the top wall pushing the top plate down (> 0)
    const scalar PwallBottom = Fb.wall().y()/A, PwallTop = -Ft.wall().y()/A;
    const scalar wallGap = gapToWallAbove(sys, sys.groups()[gt]);

    const scalar gammaDot = cell.gammaDot();
    const scalar J = s.etaFluid()*gammaDot/Pimp;
    const scalar I = gammaDot*dMean/std::sqrt(Pimp/rhoP);
    const auto& counts = sys.diagnostics().counts(true);

    return List<scalar>
    ({
        mesh_.time().value(), strain_, gap, phi, Pbottom, Ptop, tau, tau/Pimp,
        tauN/Pimp, tauT/Pimp, tauL/Pimp, (tauH + tauL)/Pimp, J, I, I*I/J,
        J + alphaPhi_*I*I, counts.rolling, counts.sliding,
        counts.rolling > 0 ? counts.sliding/counts.rolling : 0,
        counts.rollingFree, counts.slidingFree, PwallBottom, PwallTop,
        wallGap, sys.groups()[gt].velocity.y()
    });
}


void Foam::functionObjects::shearCellRheometry::writeSummary() const
{
    const List<scalar>& strain = samples_[1];
    const label n = strain.size();
    if (n == 0 || !Pstream::master())
    {
        return;
    }

    label first = 0, last = n;
    bool detected = false;
    if (haveWindow_)
    {
        while (first < n && strain[first] < windowStart_) ++first;
        while (last > first && strain[last - 1] > windowEnd_) --last;
    }
    else
    {
        first = steadyStatistics::steadyStart(samples_[3]);   // phi
        detected = true;
    }

    const particleSuspension& s = suspension();
    const shearCell& cell = shearCellOf(s);
    const dem::System& sys = cell.demSystem();
    const dem::Vec3& L = sys.box().length();
    // the validated law, not the dictionary: mu_f is the Coulomb coefficient
    // of the slip test (muS; equal to muK when 'mu' is given), 0 without a
    // tangential model; e_dry the restitution the damping is set for
    const scalar muF = cell.law().slipTestFriction();
    const scalar eDry = cell.law().dryRestitution();
    const dem::ParticleStore& P = sys.particles();
    scalar d = 0, rhoP = 0;
    label nm = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (P.group[i] < 0) { d += 2*P.radius[i]; rhoP += P.density[i]; ++nm; }
    }
    d /= max(label(1), nm);
    rhoP /= max(label(1), nm);
    const scalar Pimp = cell.imposedPressure();

    const fileName dir(time_.globalPath()/"postProcessing"/name());
    mkDir(dir);
    OFstream os(dir/"summary.json");
    os.precision(10);
    os  << "{\n"
        << "  \"case\": \"" << time_.globalCaseName().c_str() << "\",\n"
        << "  \"parameters\": {\"eta_f\": " << s.etaFluid()
        << ", \"rho_f\": " << s.rhoFluid() << ", \"rho_p\": " << rhoP
        << ", \"d\": " << d << ", \"gammaDot\": " << cell.gammaDot()
        << ", \"P_imposed\": " << Pimp << ", \"mu_f\": " << muF
        << ", \"e_dry\": " << eDry << ", \"alpha_phi\": " << alphaPhi_
        << ", \"Lx\": " << L.x() << ", \"Lz\": " << L.z() << "},\n"
        << "  \"window\": {\"strainStart\": " << strain[min(first, n - 1)]
        << ", \"strainEnd\": " << strain[max(last - 1, label(0))]
        << ", \"samples\": " << last - first
        << ", \"transientDetected\": " << (detected ? "true" : "false") << "},\n"
        << "  \"quantities\": {\n";
    for (label c = 1; c < columns_.size(); ++c)
    {
        if (columns_[c] == "chi")
        {
            continue;   // a ratio: as the ratio of the totals below
        }
        scalar m, e;
        steadyStatistics::meanAndError(samples_[c], first, last, m, e);
        os  << "    \"" << columns_[c] << "\": {\"mean\": " << m
            << ", \"stderr\": " << e << "}";
        // P: the imposed pressure, for the post-processing's convenience
        os  << (c + 1 < columns_.size() ? ",\n" : ",\n");
    }
    // chi both ways (doc/rheometry.md): mobile-mobile contacts, and all
    // contacts (plates and walls included); ratios of the window's totals
    const auto ratio = [&](const char* key, const UList<scalar>& num, const UList<scalar>& den)
    {
        scalar r, e;
        steadyStatistics::ratioOfTotals(num, den, first, last, r, e);
        os  << "    \"" << key << "\": {\"mean\": " << r << ", \"stderr\": "
            << e << "},\n";
    };
    const List<scalar>& rMM = samples_[column("nRollingMM")];
    const List<scalar>& sMM = samples_[column("nSlidingMM")];
    const List<scalar>& rAll = samples_[column("nRolling")];
    const List<scalar>& sAll = samples_[column("nSliding")];
    ratio("chiRatio", sMM, rMM);
    ratio("slidingFraction", sMM, List<scalar>(rMM + sMM));
    ratio("chiRatioAll", sAll, rAll);
    ratio("slidingFractionAll", sAll, List<scalar>(rAll + sAll));
    os  << "    \"P\": {\"mean\": " << Pimp << ", \"stderr\": 0}\n"
        << "  },\n";

    // The top plate against the top wall: samples within the cut-off
    const List<scalar>& wg = samples_[column("wallGap")];
    const scalar cutoff = cell.law().extraCutoff();
    label within = 0, touched = 0, withinAll = 0;
    scalar minGap = GREAT;
    forAll(wg, i)
    {
        minGap = min(minGap, wg[i]);
        withinAll += (wg[i] <= cutoff);
        if (i >= first && i < last)
        {
            within += (wg[i] <= cutoff);
            touched += (wg[i] <= 0);
        }
    }
    os  << "  \"topWall\": {\"cutoff\": " << cutoff << ", \"minGap\": " << minGap
        << ", \"samplesWithinCutoff\": " << withinAll
        << ", \"windowSamplesWithinCutoff\": " << within
        << ", \"windowSamplesTouching\": " << touched
        << ", \"flagged\": " << (within ? "true" : "false") << "}\n}\n";
    if (within)
    {
        WarningInFunction
            << name() << ": the top plate was within the lubrication cut-off ("
            << cutoff << " m) of the top wall in " << within << " of the "
            << last - first << " samples of the steady window (" << touched
            << " touching): the dilation was capped there; summary.json"
            << " is flagged (topWall.flagged)" << endl;
    }

    Info<< type() << " " << name() << ": steady window strain "
        << strain[min(first, n - 1)] << " to " << strain[max(last - 1, label(0))]
        << (detected ? " (transient detected)" : "") << ", summary "
        << dir/"summary.json" << endl;
}


Foam::label Foam::functionObjects::shearCellRheometry::column
(
    const word& name
) const
{
    const label c = columns_.find(name);
    if (c < 0)
    {
        FatalErrorInFunction << "No column " << name << exit(FatalError);
    }
    return c;
}


void Foam::functionObjects::shearCellRheometry::watchTopWall()
{
    // The reservoir must leave the top plate room to rise: once it is within
    // the lubrication cut-off of the top wall, wall lubrication (and at
    // contact, wall contact) holds part of its load, so P_top averages to
    // less than the suspension's pressure and phi stops falling
    const List<scalar>& wg = samples_[column("wallGap")];
    const scalar gap = wg.last();
    const scalar cutoff = shearCellOf(suspension()).law().extraCutoff();
    if (gap <= cutoff && !warnedWall_)
    {
        warnedWall_ = true;
        WarningInFunction
            << name() << ": at t = " << time_.timeName() << " (strain "
            << strain_ << ") the top plate is " << gap << " m from the top"
            << " wall, within the lubrication cut-off " << cutoff << " m:"
            << " the reservoir is too short for this dilation (raise Ly or"
            << " reservoirHeight in system/shearCellDict); the wall forces"
            << " are reported apart (P_wallTop)" << endl;
    }
    if (gap <= 0 && stopOnWallContact_)
    {
        writeSummary();
        FatalErrorInFunction
            << name() << ": at t = " << time_.timeName() << " (strain "
            << strain_ << ") the top plate touches the top wall (gap " << gap
            << " m): the suspension can dilate no further and P_top no longer"
            << " equals the imposed P. Stopped; postProcessing/" << name()
            << "/summary.json is written and flagged (topWall.flagged)."
            << " Raise Ly or reservoirHeight in system/shearCellDict, or set"
            << " 'topWallContact warn' to go on." << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::shearCellRheometry::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    interval_ = dict.getOrDefault<label>("interval", 1);
    alphaPhi_ = dict.getOrDefault<scalar>("alphaPhi", 0.1);
    const word action(dict.getOrDefault<word>("topWallContact", "error"));
    if (action != "error" && action != "warn")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'topWallContact' in " << dict.name() << " = " << action
            << " must be error or warn" << exit(FatalIOError);
    }
    stopOnWallContact_ = (action == "error");
    if (interval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'interval' in " << dict.name() << " = " << interval_
            << " must be >= 1" << exit(FatalIOError);
    }
    // K_phi = J + alphaPhi I^2 with alphaPhi = 1/St_{v->i} (Trulsson et al.
    // 2012; Tapia et al. 2022; the seed, sec. III): a transition Stokes
    // number is positive, and a negative alphaPhi can make K negative,
    // which the fits and the log-scale plots cannot take
    if (!(alphaPhi_ >= 0) || !std::isfinite(alphaPhi_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaPhi' in " << dict.name() << " = " << alphaPhi_
            << " must be >= 0" << exit(FatalIOError);
    }
    if (dict.found("steadyStrain"))
    {
        const FixedList<scalar, 2> w(dict.get<FixedList<scalar, 2>>("steadyStrain"));
        if (!(w[1] > w[0]))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'steadyStrain' in " << dict.name() << " = " << w
                << " must be (start end) with end > start" << exit(FatalIOError);
        }
        haveWindow_ = true;
        windowStart_ = w[0];
        windowEnd_ = w[1];
    }
    return true;
}


bool Foam::functionObjects::shearCellRheometry::execute()
{
    const particleSuspension& s = suspension();
    // constant gammaDot: the strain is gammaDot t (also after a restart)
    strain_ = shearCellOf(s).gammaDot()*time_.value();
    if (time_.timeIndex() % interval_ != 0)
    {
        return true;
    }

    const List<scalar> row(measure(s));
    forAll(row, c)
    {
        // Keep the sample as rheology.dat holds it (10 digits, below): a
        // restarted run re-reads the earlier samples from that file, so the
        // summary equals the uninterrupted run's only if both use the same
        // rounded values (with unrounded ones the two differed in the last
        // digit of a standard error whenever a value did not survive the
        // 10-digit round trip)
        std::ostringstream written;
        written.precision(10);
        written << row[c];
        samples_[c].append(std::stod(written.str()));
    }

    if (Pstream::master())
    {
        if (!file_)
        {
            const fileName dir
            (
                time_.globalPath()/"postProcessing"/name()/time_.timeName(time_.startTime().value())
            );
            mkDir(dir);
            file_.reset(new OFstream(dir/"rheology.dat"));
            file_() << "#";
            for (const word& c : columns_) file_() << ' ' << c;
            file_() << endl;
        }
        OFstream& os = file_();
        os.precision(10);
        forAll(row, c)
        {
            os << (c ? " " : "") << row[c];
        }
        os << endl;
    }
    watchTopWall();     // (rheology.dat is flushed: endl)
    return true;
}


bool Foam::functionObjects::shearCellRheometry::write()
{
    return true;
}


bool Foam::functionObjects::shearCellRheometry::end()
{
    writeSummary();
    return true;
}


// ************************************************************************* //

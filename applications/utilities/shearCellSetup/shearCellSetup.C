/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
  Built on OpenFOAM v1912 (www.openfoam.com), GPL-3.0-or-later.
-------------------------------------------------------------------------------
Application
    shearCellSetup

Group
    grpPreProcessingUtilities

Description
    Sets up the pressure-imposed shear cell of the seed paper (10 d x 10.6 d
    x 10 d, 871 spheres: 773 mobile with a 5 % diameter spread and two porous
    plates of 7 x 7 spheres of 1.3 d) from system/shearCellDict, checking
    that the reservoir lets it dilate to phiMin (reservoir.H):

      system/blockMeshDict       box Lx x Ly x Lz, cyclic in x (left/right)
                                 and z (front/back), walls bottomWall (y = 0)
                                 and topWall (y = Ly)
      constant/shearCellParticles
                                 'x y z radius' rows: mobile spheres
                                 (ids 0..nMobile-1), bottom plate, top plate
      constant/shearCellGroups   rigidGroups entries bottomPlate and topPlate
                                 (#include inside rigidGroups { })
      constant/shearCellInfo     geometry, ids, P, gammaDot, U and the
                                 initial packing fraction phi

    The mobile spheres are packed by overlap-energy minimisation (FIRE) from
    random centres at their full radii; see spherePacking.H and
    doc/shearCellSetup.md.

Usage
    shearCellSetup [-case DIR] [-dict FILE]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "IFstream.H"
#include "dictionary.H"
#include "wordRes.H"
#include "checkKeywords.H"
#include "checkNumberRange.H"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "spherePacking.H"
#include "reservoir.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Stop with a message naming the file, the keyword and its value
[[noreturn]] void badValue
(
    const dictionary& dict,
    const word& key,
    const std::string& value,
    const std::string& why
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key.c_str() << "' in " << dict.name() << " = "
        << value.c_str() << ": " << why.c_str() << exit(FatalIOError);
    ::abort();
}


} // End anonymous namespace

#include "setupOutput.H"


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write blockMeshDict, the particle file, the plate rigid groups and"
        " constant/shearCellInfo of a pressure-imposed shear cell from"
        " system/shearCellDict"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("dict", "file", "Use an alternative shearCellDict");

    #include "setRootCase.H"

    const fileName caseDir(args.path());
    fileName dictPath(caseDir/"system"/"shearCellDict");
    if (args.found("dict"))
    {
        dictPath = args.get<fileName>("dict");
        dictPath.expand();
        if (!dictPath.isAbsolute()) dictPath = cwd()/dictPath;
    }

    // 1e400 in the dictionary: a clear error, not SIGFPE in the tokenizer
    checkNumberRange(dictPath);

    IFstream dictStream(dictPath);
    if (!dictStream.good())
    {
        FatalErrorInFunction
            << "Cannot open " << dictPath << exit(FatalError);
    }
    const dictionary dict(dictStream);

    // ----------------------------------------------------------------------
    // Input, every keyword checked

    const wordList allowed
    ({
        "d", "Lx", "Ly", "Lz", "cellsPerD",
        "nMobile", "sizeSpread", "sizeDistribution",
        "plateSphereDiameter", "plateSpheresPerSide", "plateOffset",
        "reservoirHeight", "seed", "P", "gammaDot",
        "clearance", "maxIterations", "phiMin", "topWallMargin"
    });
    checkKeywords(dict, allowed);

    auto positive = [&dict](const word& key)
    {
        const scalar v = dict.get<scalar>(key);
        if (!(v > 0) || !std::isfinite(v)) badValue(dict, key, str(v), "must be > 0");
        return v;
    };
    auto nonNegative = [&dict](const word& key, const scalar deflt, const bool optional)
    {
        const scalar v =
            optional ? dict.getOrDefault<scalar>(key, deflt) : dict.get<scalar>(key);
        if (!(v >= 0) || !std::isfinite(v)) badValue(dict, key, str(v), "must be >= 0");
        return v;
    };

    const scalar dMetres = positive("d");
    const scalar Lx = positive("Lx");               // all lengths in d
    const scalar Ly = positive("Ly");
    const scalar Lz = positive("Lz");
    const scalar cellsPerD = positive("cellsPerD");
    const label nMobile = dict.get<label>("nMobile");
    if (nMobile < 1) badValue(dict, "nMobile", str(long(nMobile)), "must be >= 1");
    const scalar spread = nonNegative("sizeSpread", 0, false);
    if (spread >= 0.25)
    {
        badValue(dict, "sizeSpread", str(spread),
            "must be < 0.25 (relative standard deviation of the diameter)");
    }
    const word distribution(dict.getOrDefault<word>("sizeDistribution", "normal"));
    if (distribution != "normal" && distribution != "uniform")
    {
        badValue(dict, "sizeDistribution", distribution, "must be normal or uniform");
    }
    const scalar Dp = positive("plateSphereDiameter");
    const scalar rp = 0.5*Dp;
    const label nSide = dict.get<label>("plateSpheresPerSide");
    if (nSide < 1)
    {
        badValue(dict, "plateSpheresPerSide", str(long(nSide)), "must be >= 1");
    }
    const scalar yB = dict.getOrDefault<scalar>("plateOffset", rp);
    if (!(yB >= rp) || !std::isfinite(yB))
    {
        badValue(dict, "plateOffset", str(yB),
            "must be >= plateSphereDiameter/2 = " + str(rp)
          + " (the bottom plate spheres would cut the bottom wall)");
    }
    const scalar reservoir = nonNegative("reservoirHeight", 0, false);
    const label seedIn = dict.get<label>("seed");
    if (seedIn < 0) badValue(dict, "seed", str(long(seedIn)), "must be >= 0");
    const scalar P = positive("P");
    const scalar gammaDot = nonNegative("gammaDot", 0, false);
    const scalar clearance = nonNegative("clearance", 1e-3, true);
    if (clearance > 0.1)
    {
        badValue(dict, "clearance", str(clearance), "must be <= 0.1 (in d)");
    }
    const label maxIter = dict.getOrDefault<label>("maxIterations", 100000);
    if (maxIter < 1) badValue(dict, "maxIterations", str(long(maxIter)), "must be >= 1");

    // The smallest phi the reservoir must allow (reservoir.H): default the
    // seed's law at K = 0.1; the margin below the top wall: the lubrication
    // cut-off (default the seed's 0.1 d = 2 cells at d/h = 20)
    const scalar phiMin =
        dict.getOrDefault<scalar>("phiMin", shearCell::seedPhi(0.1));
    if (!(phiMin > 0 && phiMin < 0.74))
    {
        badValue(dict, "phiMin", str(phiMin), "must be in (0, 0.74)");
    }
    const scalar wallMargin = nonNegative("topWallMargin", 0.1, true);

    const scalar yT = Ly - reservoir - rp;           // top plate centre plane
    const scalar gap = yT - yB;

    // ----------------------------------------------------------------------
    // Mobile diameters: sample standardised so that the mean is exactly d
    // and the relative standard deviation exactly sizeSpread

    shearCell::Random rng{std::uint64_t(seedIn)};
    std::vector<double> z(nMobile);
    for (auto& zi : z)
    {
        if (distribution == "uniform")
        {
            zi = std::sqrt(3.0)*(2*rng.uniform() - 1);
        }
        else
        {
            do { zi = rng.normal(); } while (std::abs(zi) > 3);
        }
    }
    double zMean = 0, zVar = 0;
    for (double zi : z) zMean += zi;
    zMean /= nMobile;
    for (double zi : z) zVar += (zi - zMean)*(zi - zMean);
    const double zStd = nMobile > 1 ? std::sqrt(zVar/nMobile) : 0;
    std::vector<double> D(nMobile, 1.0), radius(nMobile);
    double Dmin = 1, Dmax = 1;
    for (label i = 0; i < nMobile; ++i)
    {
        if (zStd > 0) D[i] = 1 + spread*(z[i] - zMean)/zStd;
        radius[i] = 0.5*D[i];
        Dmin = std::min(Dmin, D[i]);
        Dmax = std::max(Dmax, D[i]);
    }

    // ----------------------------------------------------------------------
    // Geometry checks

    if (!(gap > Dp + clearance))
    {
        badValue(dict, "reservoirHeight", str(reservoir),
            "leaves a gap of " + str(gap) + " d between the plate planes (y = "
          + str(yB) + " and " + str(yT) + " d); it must exceed"
            " plateSphereDiameter = " + str(Dp) + " d");
    }
    const scalar sx = Lx/nSide, sz = Lz/nSide;
    if (!(std::min(sx, sz) > Dp + clearance))
    {
        badValue(dict, "plateSpheresPerSide", str(long(nSide)),
            "spacing min(Lx, Lz)/plateSpheresPerSide = " + str(std::min(sx, sz))
          + " d must exceed plateSphereDiameter + clearance = "
          + str(Dp + clearance) + " d (plate spheres would touch)");
    }
    const scalar reach = std::max(Dmax, 0.5*(Dmax + Dp)) + 2*clearance;
    for (const auto& Lk : {std::make_pair("Lx", Lx), std::make_pair("Lz", Lz)})
    {
        if (!(Lk.second > 2*reach))
        {
            badValue(dict, Lk.first, str(Lk.second),
                "a periodic length must exceed twice the largest contact"
                " distance (" + str(2*reach) + " d)");
        }
    }

    // Plate spheres: square lattice, bottom plate then top plate
    std::vector<shearCell::Vec> plate;
    for (const scalar yp : {yB, yT})
    {
        for (label i = 0; i < nSide; ++i)
        {
            for (label k = 0; k < nSide; ++k)
            {
                plate.push_back({(i + 0.5)*sx, yp, (k + 0.5)*sz});
            }
        }
    }
    const label nPlate = nSide*nSide;

    // Volumes (in d^3) for phi
    double plateInside = 0;
    for (const auto& c : plate)
    {
        plateInside += shearCell::sphereVolumeBetween(c[1], rp, yB, yT);
    }
    const double available = Lx*Lz*gap - plateInside;
    double mobileVolume = 0;
    for (double r : radius) mobileVolume += 4.0/3.0*M_PI*r*r*r;
    const double phiNominal = mobileVolume/available;
    const double meanVolume = mobileVolume/nMobile;

    Info<< "shearCellSetup: " << dictPath << nl
        << "    box " << Lx << " x " << Ly << " x " << Lz << " d, d = "
        << dMetres << " m" << nl
        << "    " << nMobile << " mobile spheres, diameter spread " << spread
        << " (" << distribution.c_str() << ", truncated at 3 sigma for normal),"
        << " min/max " << Dmin << "/" << Dmax << " d" << nl
        << "    plates " << nSide << " x " << nSide << " spheres of " << Dp
        << " d at y = " << yB << " and " << yT << " d (gap " << gap << " d)" << nl
        << "    target phi (all mobile volume / available volume) = "
        << phiNominal << endl;

    const double phiLimit = 0.70;
    if (phiNominal > phiLimit)
    {
        FatalErrorInFunction
            << "Impossible packing: nMobile = " << nMobile << " spheres (entry"
            << " 'nMobile' in " << dict.name() << ") need phi = " << phiNominal
            << " between the plates, above the random-packing limit "
            << phiLimit << "; 0 of " << nMobile << " spheres were placed"
            << " (not attempted)." << nl
            << "    At most about "
            << label(0.64*available/meanVolume)
            << " spheres fit (phi = 0.64); lower nMobile or raise the gap"
            << " (reservoirHeight, Ly)." << exit(FatalError);
    }

    // ----------------------------------------------------------------------
    // Packing

    shearCell::PackingInput pin;
    pin.Lx = Lx; pin.Ly = Ly; pin.Lz = Lz;
    pin.yLo = yB; pin.yHi = yT;
    pin.radius = radius;
    pin.fixedCentre = plate;
    pin.fixedRadius.assign(plate.size(), rp);
    pin.clearance = clearance;
    pin.maxIterations = maxIter;
    pin.seed = std::uint64_t(seedIn) + 7919;      // positions: own stream
    pin.progress = [](long it, double E, double ov)
    {
        Info<< "    iteration " << it << ": overlap energy " << E
            << ", largest overlap " << ov << " d" << endl;
    };

    const auto t0 = std::chrono::steady_clock::now();
    shearCell::Packer packer(pin);
    const shearCell::PackingResult res = packer.run();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (!res.converged)
    {
        FatalErrorInFunction
            << "Impossible packing: after " << res.iterations
            << " iterations (" << seconds << " s) only " << res.nOverlapFree
            << " of " << nMobile << " spheres were placed without overlap"
            << " at their full radii (largest remaining overlap "
            << res.maxOverlap << " d; clearance " << clearance << " d)." << nl
            << "    The quench jammed; " << res.stages << " compression stages"
            << " packed all spheres at most at " << res.lambdaBest
            << " of their radii, i.e. phi = "
            << std::pow(res.lambdaBest, 3)*phiNominal << "." << nl
            << "    nMobile = " << nMobile << " (entry 'nMobile' in "
            << dict.name() << ") needs phi = " << phiNominal
            << " between the plates: lower nMobile, raise the gap"
            << " (reservoirHeight, Ly) or raise maxIterations."
            << exit(FatalError);
    }

    double mobileInside = 0;
    for (label i = 0; i < nMobile; ++i)
    {
        mobileInside +=
            shearCell::sphereVolumeBetween(res.centre[i][1], radius[i], yB, yT);
    }
    const double phi = mobileInside/available;

    // Room to dilate: the top plate must be able to rise far enough for phiMin
    const shearCell::Reservoir room = shearCell::reservoirReach
    (
        Lx, Ly, Lz, yB, Dp, nPlate, mobileVolume, wallMargin, phiMin
    );
    if (!(room.phiMin <= phiMin))
    {
        badValue(dict, "Ly", str(Ly),
            "the top plate can rise only to a gap of " + str(room.gapMax)
          + " d (its spheres topWallMargin = " + str(wallMargin) + " d below the"
            " top wall), where phi = " + str(room.phiMin) + " > phiMin = "
          + str(phiMin) + ": the cell could not dilate to phiMin. Ly >= "
          + str(room.LyNeeded) + " d (same reservoirHeight + the difference)"
            " or fewer mobile spheres are needed");
    }

    Info<< "    packed in " << res.iterations << " FIRE iterations ("
 << (res.stages
            ? "quench jammed, " + std::to_string(res.stages) + " compression stages"
            : std::string("quench")).c_str()
        << "), " << seconds << " s" << nl
        << "    phi (paper definition) = " << phi << nl
        << "    reservoir: the top plate can rise to a gap of " << room.gapMax
        << " d (topWallMargin " << wallMargin << " d): smallest phi "
        << room.phiMin << " <= phiMin " << phiMin << " (Ly for phiMin: "
        << room.LyNeeded << " d)" << nl << endl;

    // ----------------------------------------------------------------------
    // Mesh size

    label nCells[3];
    {
        const scalar L[3] = {Lx, Ly, Lz};
        const char* name[3] = {"Lx", "Ly", "Lz"};
        for (int k = 0; k < 3; ++k)
        {
            const scalar n = cellsPerD*L[k];
            nCells[k] = std::max(label(1), label(std::round(n)));
            if (std::abs(n - nCells[k]) > 1e-6*n)
            {
                WarningInFunction
                    << "cellsPerD*" << name[k] << " = " << cellsPerD << "*"
                    << L[k] << " = " << n << " is not an integer: using "
                    << nCells[k] << " cells, cell size " << name[k] << "/"
                    << nCells[k] << " = " << L[k]/nCells[k] << " d = "
                    << L[k]/nCells[k]*dMetres << " m instead of 1/cellsPerD = "
                    << 1/cellsPerD << " d (cells are not cubic)" << endl;
            }
        }
    }

    const scalar m = dMetres;                // d -> metres
    const scalar U = gammaDot*gap*m;         // relative plate speed [m/s]
    const scalar load = P*Lx*Lz*m*m;         // [N]
    const label bFirst = nMobile, bLast = nMobile + nPlate - 1;
    const label tFirst = nMobile + nPlate, tLast = nMobile + 2*nPlate - 1;

    writeBlockMeshDict(caseDir, Lx, Ly, Lz, m, nCells);

    // constant/shearCellParticles
    {
        std::ofstream os;
        openOut(os, caseDir/"constant"/"shearCellParticles");
        os  << "# Shear cell particles, written by shearCellSetup (seed "
            << seedIn << ")\n"
            << "# Columns: x y z radius [m]; row k is particle id k.\n"
            << "# ids 0.." << nMobile - 1 << ": " << nMobile
            << " mobile spheres, mean diameter " << m << " m, relative std "
            << spread << " (" << distribution << ")\n"
            << "# ids " << bFirst << ".." << bLast << ": bottom plate, "
            << nPlate << " spheres of diameter " << Dp*m << " m at y = "
            << yB*m << " m\n"
            << "# ids " << tFirst << ".." << tLast << ": top plate, "
            << nPlate << " spheres of diameter " << Dp*m << " m at y = "
            << yT*m << " m\n"
            << "# " << nMobile + 2*nPlate << " particles in all; initial phi "
            << phi << "\n";
        for (label i = 0; i < nMobile; ++i)
        {
            const auto& c = res.centre[i];
            os << c[0]*m << ' ' << c[1]*m << ' ' << c[2]*m << ' '
               << radius[i]*m << '\n';
        }
        for (const auto& c : plate)
        {
            os << c[0]*m << ' ' << c[1]*m << ' ' << c[2]*m << ' ' << rp*m << '\n';
        }
    }

    // constant/shearCellGroups: entries for rigidGroups { #include ... }
    {
        std::ofstream os;
        openOut(os, caseDir/"constant"/"shearCellGroups");
        os  << "// Shear-cell plates, written by shearCellSetup: include inside\n"
            << "//     rigidGroups { #include \"shearCellGroups\" }\n"
            << "// of constant/suspensionProperties (no FoamFile header on"
            << " purpose).\n"
            << "// U = gammaDot*gap = " << gammaDot << "*" << gap*m << " = "
            << U << " m/s; load = P*Lx*Lz = " << P << "*" << Lx*m << "*"
            << Lz*m << " = " << load << " N\n\n"
            << "bottomPlate\n{\n"
            << "    members ";
        writeLabels(os, bFirst, bLast);
        os  << ";\n"
            << "    axes     (prescribed fixed fixed);\n"
            << "    velocity (" << -0.5*U << " 0 0);\n"
            << "}\n\n"
            << "topPlate\n{\n"
            << "    members ";
        writeLabels(os, tFirst, tLast);
        os  << ";\n"
            << "    axes     (prescribed free fixed);\n"
            << "    velocity (" << 0.5*U << " 0 0);\n"
            << "    load     (0 " << -load << " 0);\n"
            << "}\n";
    }

    // constant/shearCellInfo
    {
        std::ofstream os;
        openOut(os, caseDir/"constant"/"shearCellInfo");
        foamHeader(os, "shearCellInfo", "constant");
        os  << "// Shear-cell numbers for the rheometry (SI units)\n\n"
            << "d                   " << m << ";  // mean mobile diameter [m]\n"
            << "Lx                  " << Lx*m << ";\n"
            << "Ly                  " << Ly*m << ";\n"
            << "Lz                  " << Lz*m << ";\n"
            << "cells               (" << nCells[0] << " " << nCells[1] << " "
            << nCells[2] << ");\n"
            << "plateSphereDiameter " << Dp*m << ";\n"
            << "plateSpheresPerSide " << nSide << ";\n"
            << "yBottomPlate        " << yB*m << ";  // plate-sphere centre planes\n"
            << "yTopPlate           " << yT*m << ";\n"
            << "gap                 " << gap*m << ";  // yTopPlate - yBottomPlate\n"
            << "nMobile             " << nMobile << ";\n"
            << "mobileIds           (0 " << nMobile - 1 << ");  // first last\n"
            << "bottomPlateIds      (" << bFirst << " " << bLast << ");\n"
            << "topPlateIds         (" << tFirst << " " << tLast << ");\n"
            << "nParticles          " << nMobile + 2*nPlate << ";\n"
            << "sizeSpread          " << spread << ";\n"
            << "sizeDistribution    " << distribution << ";\n"
            << "dMin                " << Dmin*m << ";\n"
            << "dMax                " << Dmax*m << ";\n"
            << "P                   " << P << ";  // [Pa]\n"
            << "gammaDot            " << gammaDot << ";  // [1/s]\n"
            << "U                   " << U << ";  // gammaDot*gap, plates at -U/2, +U/2 [m/s]\n"
            << "load                " << load << ";  // P*Lx*Lz on the top plate [N]\n"
            << "// phi = mobile volume between the plate planes /\n"
            << "//       (Lx*Lz*gap - plate-sphere volume between the planes)\n"
            << "mobileVolumeBetweenPlanes " << mobileInside*m*m*m << ";\n"
            << "plateVolumeBetweenPlanes  " << plateInside*m*m*m << ";\n"
            << "availableVolume     " << available*m*m*m << ";\n"
            << "phi                 " << phi << ";\n"
            << "phiAllMobile        " << phiNominal << ";  // all mobile volume / available\n"
            << "// room to dilate: the top plate rises at most until its spheres are\n"
            << "// topWallMargin below the top wall (gap gapMax), where phi = phiMinReachable\n"
            << "topWallMargin       " << wallMargin*m << ";\n"
            << "gapMax              " << room.gapMax*m << ";\n"
            << "phiMinReachable     " << room.phiMin << ";\n"
            << "phiMinRequested     " << phiMin << ";  // phiMin (default: seed law at K = 0.1)\n"
            << "LyForPhiMin         " << room.LyNeeded*m << ";\n"
            << "seed                " << seedIn << ";\n"
            << "clearance           " << clearance*m << ";  // minimum gap [m]\n"
            << "packingIterations   " << res.iterations << ";\n"
            << "packingSeconds      " << seconds << ";\n\n"
            << "// ************************************************************************* //\n";
    }

    Info<< "Wrote system/blockMeshDict (" << nCells[0] << " x " << nCells[1]
        << " x " << nCells[2] << " cells), constant/shearCellParticles ("
        << nMobile + 2*nPlate << " particles), constant/shearCellGroups,"
        << " constant/shearCellInfo" << nl
        << "    U = " << U << " m/s, top-plate load " << load << " N" << nl
        << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //

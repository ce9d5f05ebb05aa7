/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Application
    Test-solidFraction

Description
    Checks the immersed boundary's solid fraction on the case's mesh: a
    sphere of diameter d = (d/h) h is placed at nSamples quasi-random
    positions (some straddling the cyclic patches, where the periodic
    images must make up the volume) and sum(alpha_s V) is compared with
    4/3 pi R^3. Also checks the solid fraction is smooth: moving the sphere
    by h/100 changes the volume by less than 1e-3 relative, and that the
    two cell searches agree: the default (rows of the box grid where the
    mesh is one) and 'cellSearch buckets' give every cell the same alpha_s
    to 1e-12 (they differ only in the order of a cut cell's corner sum).
    Last, a polydisperse set (radii R (1 +- 0.05), quasi-random positions)
    in one update: every rank holds the level-set calibration of every
    radius, also of the spheres far from its cells, each equal bit for bit
    to the calibration of the first sphere of that R/h done here, and
    every sphere's volume is within the tolerance.
    Exits 1 when an error exceeds -tolerance (default 5e-3).

Usage
    Test-solidFraction -dOverH 8 [-samples 20] [-tolerance 5e-3] [-parallel]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "immersedBoundary.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addOption("dOverH", "scalar", "sphere diameter in cells");
    argList::addOption("samples", "label", "number of positions (20)");
    argList::addOption("tolerance", "scalar", "relative volume tolerance (5e-3)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar dOverH = args.get<scalar>("dOverH");
    const label nSamples = args.getOrDefault<label>("samples", 20);
    const scalar tol = args.getOrDefault<scalar>("tolerance", 5e-3);

    immersedBoundary ib(mesh, dictionary(), 1e-6);    // (nu: unused for volumes)
    dictionary bucketsDict;
    bucketsDict.add("cellSearch", word("buckets"));
    immersedBoundary ibBuckets(mesh, bucketsDict, 1e-6);
    const scalar h = ib.cellSize();
    const scalar R = 0.5*dOverH*h;
    const scalar exact = 4.0/3.0*constant::mathematical::pi*pow3(R);
    const boundBox& bb = ib.periodic().bounds();

    // Point n of a golden-ratio sequence over the whole box, from offset
    // (fractions of the box): positions near and across the cyclic patches
    // are included
    const auto boxPoint = [&bb](const vector& offset, const label n)
    {
        const scalar g1 = 0.7548776662466927, g2 = 0.5698402909980532;
        return point
        (
            bb.min().x() + bb.span().x()*std::fmod(offset.x() + n*g1, 1.0),
            bb.min().y() + bb.span().y()*std::fmod(offset.y() + n*g2, 1.0),
            bb.min().z() + bb.span().z()*std::fmod(offset.z() + n*(g1 + g2), 1.0)
        );
    };

    scalar worst = 0, worstJump = 0, worstSearch = 0;
    for (label s = 0; s < nSamples; ++s)
    {
        point c = boxPoint(vector(0.1, 0.3, 0.7), s);
        ibParticle p;
        p.id = 0;
        p.radius = R;

        p.centre = c;
        ib.update(List<ibParticle>(1, p));
        const scalar v0 = ib.particleVolumes()[0];
        ibBuckets.update(List<ibParticle>(1, p));
        const scalar searchDiff =
            gMax(mag(ib.alphaS().primitiveField() - ibBuckets.alphaS().primitiveField())());
        worstSearch = max(worstSearch, searchDiff);

        p.centre = c + vector(0.01*h, 0.007*h, 0.003*h);
        ib.update(List<ibParticle>(1, p));
        const scalar v1 = ib.particleVolumes()[0];

        const scalar err = v0/exact - 1;
        const scalar jump = mag(v1 - v0)/exact;
        worst = max(worst, mag(err));
        worstJump = max(worstJump, jump);
        Info<< "sample " << s << " centre " << c << ": sum(alpha V)/V - 1 = "
            << err << ", change for a h/100 shift = " << jump
            << ", max |alpha_s - alpha_s(buckets)| = " << searchDiff << nl;
    }

    Info<< nl << "d/h = " << dOverH << ": max |volume error| = " << worst
        << " (tolerance " << tol << "), max change for h/100 shift = "
        << worstJump << " (tolerance 1e-3), max |alpha_s - alpha_s(buckets)| = "
        << worstSearch << " (tolerance 1e-12)" << endl;

    // Polydisperse: the ranks share the calibrations out and exchange them
    const label nPoly = 24;
    List<ibParticle> poly(nPoly);
    forAll(poly, k)
    {
        poly[k].id = k;
        poly[k].radius = R*(0.95 + 0.1*std::fmod(0.2 + k*0.6180339887498949, 1.0));
        poly[k].centre = boxPoint(vector(0.4, 0.6, 0.9), k);
    }
    ib.update(poly);
    const List<scalar> polyVolumes = ib.particleVolumes();
    label calibrationMismatches = 0;
    scalar worstPoly = 0;
    forAll(poly, k)
    {
        const scalar Rk = poly[k].radius;
        // the first sphere of this R/h: the radius that was calibrated
        label first = 0;
        while
        (
            levelSetSolidFraction::key(poly[first].radius, h)
         != levelSetSolidFraction::key(Rk, h)
        )
        {
            ++first;
        }
        const bool same =
            ib.levelSet().calibrated(Rk, h)
         && ib.levelSet().levelSetRadius(Rk, h)
         == levelSetSolidFraction::calibrate(poly[first].radius, h)*h;
        if (!same)
        {
            ++calibrationMismatches;
        }
        worstPoly = max
        (
            worstPoly,
            mag(polyVolumes[k]/(4.0/3.0*constant::mathematical::pi*pow3(Rk)) - 1)
        );
    }
    reduce(calibrationMismatches, sumOp<label>());
    Info<< "polydisperse: " << nPoly << " radii, calibrations differing from"
        << " the local one (all ranks) = " << calibrationMismatches
        << ", max |volume error| = " << worstPoly << " (tolerance " << tol
        << ")" << endl;

    const bool pass =
        worst < tol && worstJump < 1e-3 && worstSearch < 1e-12
     && calibrationMismatches == 0 && worstPoly < tol;
    Info<< (pass ? "PASS" : "FAIL") << endl;
    return pass ? 0 : 1;
}

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Description
    Axis-aligned box cells for the corner distances of coverImage.

    The level-set fraction of a cut cell needs the signed distance of each
    of its corners to the image (levelSetSolidFraction::cornerFraction).
    Read through the mesh points, every cut cell costs a cellPoints list
    and eight scattered point reads (memory latency, not arithmetic: the
    largest cost of the particle geometry on the shear-cell meshes). A
    hexahedron whose eight corners lie on its own bounding box has corners
    that are the combinations of two coordinates per axis. The mesh's point
    coordinates per axis, merged where they differ by less than
    planeTolerance times the cell size (blockMesh's points on one grid
    plane differ in the last bits), give the planes; a box cell is then
    three plane indices and the order of its corners in cellPoints, and its
    corner distances come from six coordinate differences. The corners so
    placed are the mesh points to within that tolerance (fractions equal
    to about 1e-9); every other cell keeps the point-based path.

\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"

#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{
    //- Coordinates closer than this times the cell's size are one plane
    constexpr Foam::scalar planeTolerance = 1e-9;
}


void Foam::immersedBoundary::buildBoxCells()
{
    const pointField& pts = mesh_.points();
    const labelListList& cellPts = mesh_.cellPoints();
    const scalar tol = planeTolerance*h_;

    // Planes: the sorted coordinates, a new plane where one is more than
    // tol above the last plane (its lowest coordinate)
    for (direction d = 0; d < 3; ++d)
    {
        std::vector<scalar> x(pts.size());
        forAll(pts, pointi)
        {
            x[pointi] = pts[pointi][d];
        }
        std::sort(x.begin(), x.end());
        DynamicList<scalar> planes;
        for (const scalar v : x)
        {
            if (planes.empty() || v - planes.last() > tol)
            {
                planes.append(v);
            }
        }
        planes_[d].transfer(planes);
    }
    // the plane of coordinate v: the last one at or below v + tol, -1
    // where v is not within tol of it
    const auto planeOf = [&](const direction d, const scalar v)
    {
        const scalarList& p = planes_[d];
        const label i = label(std::upper_bound(p.begin(), p.end(), v + tol) - p.begin()) - 1;
        return (i >= 0 && mag(v - p[i]) <= tol) ? i : label(-1);
    };

    boxCells_.setSize(bucketCells_.size());
    label nBox = 0;
    forAll(boxCells_, n)
    {
        boxCell& bc = boxCells_[n];
        const label celli = bucketCells_[n];
        bc.order = -1;
        const labelList& corners = cellPts[celli];
        if (corners.size() != 8)
        {
            continue;
        }
        point lo(pts[corners[0]]);
        point hi(lo);
        for (const label pointi : corners)
        {
            lo = min(lo, pts[pointi]);
            hi = max(hi, pts[pointi]);
        }
        label lower[3];
        bool box = true;
        for (direction d = 0; d < 3 && box; ++d)
        {
            lower[d] = planeOf(d, lo[d]);
            // the two coordinates: neighbouring planes
            box = lower[d] >= 0 && planeOf(d, hi[d]) == lower[d] + 1;
        }
        // each corner on one of the 2 x 2 x 2 combinations, each once
        label order = 0;
        label seen = 0;
        forAll(corners, k)
        {
            if (!box)
            {
                break;
            }
            const point& p = pts[corners[k]];
            label code = 0;
            for (direction d = 0; d < 3; ++d)
            {
                if (mag(p[d] - hi[d]) <= tol)
                {
                    code |= 1 << d;
                }
                else if (mag(p[d] - lo[d]) > tol)
                {
                    box = false;
                }
            }
            box = box && !(seen & (1 << code));
            seen |= 1 << code;
            order |= code << (3*k);
        }
        if (!box)
        {
            continue;
        }
        bc.i = lower[0];
        bc.j = lower[1];
        bc.k = lower[2];
        bc.order = order;
        ++nBox;
    }

    // The point-based path needs its scratch only where some cell uses it
    if (nBox < mesh_.nCells())
    {
        pointPhi_.setSize(mesh_.nPoints(), 0);
        pointStamp_.setSize(mesh_.nPoints(), -1);
    }
    Info<< "immersedBoundary: " << returnReduce(nBox, sumOp<label>())
        << " of " << returnReduce(mesh_.nCells(), sumOp<label>())
        << " cells are axis-aligned boxes (corner distances from the mesh's "
        << planes_[0].size() << " x " << planes_[1].size() << " x "
        << planes_[2].size() << " coordinate planes on this rank)" << endl;
}


// ************************************************************************* //

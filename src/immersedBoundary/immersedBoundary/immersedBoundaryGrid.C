/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Description
    Cell search on a grid of box cells: where every local cell is an
    axis-aligned box on the coordinate planes (buildBoxCells), the cells
    are a (possibly incomplete) i-j-k grid, and the cells of a sphere are
    found row by row: per (j, k) row of the sphere's bounding box, only the
    x range the sphere can reach, every box's geometry from the planes.

    Why: the bucket path reads a centre, a reach and a corner order per
    candidate slot, and those loads (a cache miss at every bucket) were
    most of its time; its candidates are whole buckets of side 2h, about
    twice the cells within reach at d/h = 8. Row by row, nothing per cell
    is read but the label of a covered one, the corner distances of a cut
    cell's shared face are computed once, and the covers come in ascending
    grid order, which on a blockMesh mesh (x fastest) is ascending cell
    order: every later loop over a particle's covers (solid fractions,
    target velocity, loads) reads the cell fields in rows.

\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    //- Slabs [p[i], p[i + 1]] of the sorted planes p that meet (a, b):
    //  first and last index (last < first where none)
    inline void slabRange
    (
        const Foam::scalarList& p,
        const Foam::scalar a,
        const Foam::scalar b,
        Foam::label& first,
        Foam::label& last
    )
    {
        const Foam::label nSlabs = p.size() - 1;
        first = Foam::label(std::upper_bound(p.begin(), p.end(), a) - p.begin()) - 1;
        last = Foam::label(std::lower_bound(p.begin(), p.end(), b) - p.begin()) - 1;
        first = Foam::max(first, Foam::label(0));
        last = Foam::min(last, nSlabs - 1);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::buildGrid()
{
    gridCell_.clear();
    const label nCells = bucketCells_.size();
    if (nCells == 0)
    {
        return;
    }
    for (const boxCell& bc : boxCells_)
    {
        if (bc.order < 0)
        {
            return;                         // not all boxes: buckets
        }
    }
    for (direction d = 0; d < 3; ++d)
    {
        nGrid_[d] = planes_[d].size() - 1;
    }
    // A grid much larger than the cells (a scattered set of cells on this
    // rank) would cost more memory in empty boxes than the buckets
    const scalar nBoxes = scalar(nGrid_[0])*nGrid_[1]*nGrid_[2];
    if (nBoxes > 2*scalar(nCells))
    {
        return;
    }
    labelList gridCell(label(nBoxes), -1);
    forAll(boxCells_, n)
    {
        const boxCell& bc = boxCells_[n];
        label& cell = gridCell[gridIndex(bc.i, bc.j, bc.k)];
        if (cell >= 0)
        {
            return;                         // two cells on one box: buckets
        }
        cell = bucketCells_[n];
    }
    gridCell_.transfer(gridCell);

    // What only the bucket search reads (52 bytes a cell: 440 MB for the
    // paper's 8.48 M cells on one rank) is not kept
    bucketStart_.clear();
    bucketCells_.clear();
    bucketCentres_.clear();
    bucketReach_.clear();
    boxCells_.clear();
}


void Foam::immersedBoundary::coverImageOnGrid
(
    const label p,
    const label image,
    const point& c,
    const scalar Rls
)
{
    // What the bucket path reads per candidate (centre, reach, corner order)
    // is here the planes' coordinates: nothing is loaded per candidate but
    // planes_ (a few kB), and the cell label of the covers. The shortcuts
    // use the largest cell reach R as every cell's: a box whose centre lies
    // beyond Rls + R is wholly outside, within Rls - R wholly inside, exactly
    // as cornerFraction would find it; the others get cornerFraction.
    const scalarList& px = planes_[0];
    const scalarList& py = planes_[1];
    const scalarList& pz = planes_[2];
    const scalar R = maxCellReach_;
    // a box farther than this holds no such cell (grown by 1e-6 h for the
    // planes' merging tolerance, buildBoxCells)
    const scalar far = Rls + R + 1e-6*h_;
    const scalar far2 = sqr(far);
    const scalar outside2 = sqr(Rls + R);
    const scalar inside2 = Rls > R ? sqr(Rls - R) : -1;
    DynamicList<cover>& cvs = covers_[p];

    label j0, j1, k0, k1;
    slabRange(py, c.y() - far, c.y() + far, j0, j1);
    slabRange(pz, c.z() - far, c.z() + far, k0, k1);
    for (label k = k0; k <= k1; ++k)
    {
        const scalar gz2 = slabGap2(c.z(), pz[k], pz[k + 1]);
        if (gz2 >= far2)
        {
            continue;
        }
        const scalar z0 = pz[k] - c.z();
        const scalar z1 = pz[k + 1] - c.z();
        const scalar dz2[2] = {z0*z0, z1*z1};
        const scalar mz = 0.5*(z0 + z1);
        for (label j = j0; j <= j1; ++j)
        {
            const scalar gyz2 = gz2 + slabGap2(c.y(), py[j], py[j + 1]);
            if (gyz2 >= far2)
            {
                continue;
            }
            const scalar y0 = py[j] - c.y();
            const scalar y1 = py[j + 1] - c.y();
            const scalar dy2[2] = {y0*y0, y1*y1};
            const scalar my = 0.5*(y0 + y1);
            const scalar myz2 = my*my + mz*mz;
            const scalar half = std::sqrt(far2 - gyz2);
            label i0, i1;
            slabRange(px, c.x() - half, c.x() + half, i0, i1);
            const label row = gridIndex(0, j, k);

            // Signed distances of the row's four corners on plane x:
            // corner e = s + 2t at (y_s, z_t). A cut cell's upper face is
            // the next cut cell's lower one: 4 square roots a cell, not 8.
            const auto faceCorners = [&](const scalar x, scalar phi[4])
            {
                const scalar x2 = x*x;
                for (label e = 0; e < 4; ++e)
                {
                    phi[e] = std::sqrt(x2 + dy2[e & 1] + dz2[e >> 1]) - Rls;
                }
            };
            scalar phiLower[4], phiUpper[4];
            label upperPlane = -1;          // the plane phiUpper is on
            for (label i = i0; i <= i1; ++i)
            {
                const label celli = gridCell_[row + i];
                if (celli < 0)
                {
                    continue;
                }
                const scalar x0 = px[i] - c.x();
                const scalar x1 = px[i + 1] - c.x();
                const scalar mx = 0.5*(x0 + x1);
                const scalar d2 = mx*mx + myz2;
                if (d2 >= outside2)
                {
                    continue;
                }
                scalar alpha = 1;
                if (d2 > inside2)
                {
                    if (upperPlane == i)
                    {
                        std::copy(phiUpper, phiUpper + 4, phiLower);
                    }
                    else
                    {
                        faceCorners(x0, phiLower);
                    }
                    faceCorners(x1, phiUpper);
                    upperPlane = i + 1;
                    alpha = levelSetSolidFraction::cornerFraction
                    (
                        8,
                        [&](const label m)
                        {
                            return m < 4 ? phiLower[m] : phiUpper[m - 4];
                        }
                    );
                    if (alpha <= 0)
                    {
                        continue;
                    }
                }
                cvs.append(cover{celli, image, alpha});
            }
        }
    }
}


// ************************************************************************* //

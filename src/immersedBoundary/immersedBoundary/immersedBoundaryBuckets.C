/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Description
    Bucket grid of the local cells for the particle -> cell search.

\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedBoundary::buildBuckets(const scalarField& cellReach)
{
    const vectorField& C = mesh_.C();
    maxCellReach_ = cellReach.size() ? max(cellReach) : 0;
    bucketSize_ = 2*h_;

    boundBox bb(C, false);          // local cell centres
    if (C.empty())
    {
        bb = boundBox(point::zero, point::zero);
    }
    bucketOrigin_ = bb.min();

    // The local cells' extent (corners, not centres): rank-local particle
    // geometry skips the images outside it (update)
    localCellBox_ = bb;
    localCellBox_.min() -= vector::uniform(maxCellReach_);
    localCellBox_.max() += vector::uniform(maxCellReach_);
    for (direction d = 0; d < 3; ++d)
    {
        nBuckets_[d] = max(label(1), label(std::floor(bb.span()[d]/bucketSize_)) + 1);
    }
    const label nTotal = nBuckets_[0]*nBuckets_[1]*nBuckets_[2];

    const auto bucketOf = [&](const point& x)
    {
        label idx[3];
        for (direction d = 0; d < 3; ++d)
        {
            idx[d] = min
            (
                max(label(std::floor((x[d] - bucketOrigin_[d])/bucketSize_)), label(0)),
                nBuckets_[d] - 1
            );
        }
        return bucketIndex(idx[0], idx[1], idx[2]);
    };

    // Counting sort of the cells by bucket (CSR)
    bucketStart_.setSize(nTotal + 1);
    bucketStart_ = 0;
    forAll(C, celli)
    {
        ++bucketStart_[bucketOf(C[celli]) + 1];
    }
    for (label b = 0; b < nTotal; ++b)
    {
        bucketStart_[b + 1] += bucketStart_[b];
    }
    bucketCells_.setSize(C.size());
    labelList fill(SubList<label>(bucketStart_, nTotal));
    forAll(C, celli)
    {
        bucketCells_[fill[bucketOf(C[celli])]++] = celli;
    }
    bucketCentres_.setSize(C.size());
    bucketReach_.setSize(C.size());
    forAll(bucketCells_, n)
    {
        bucketCentres_[n] = C[bucketCells_[n]];
        bucketReach_[n] = cellReach[bucketCells_[n]];
    }
}


void Foam::immersedBoundary::slotsNear
(
    const point& centre,
    const scalar radius,
    DynamicList<label>& slots
) const
{
    // A cell can touch the sphere only if its centre lies within
    // radius + maxCellReach of the sphere's centre: the buckets of the
    // bounding cube, less those whose box of centres lies wholly farther
    // (about half of the cube's at d/h = 8: its corners)
    slots.clear();
    const scalar reach = radius + maxCellReach_;
    const scalar reach2 = sqr(reach);
    label i0[3], i1[3];
    for (direction d = 0; d < 3; ++d)
    {
        const scalar a = (centre[d] - reach - bucketOrigin_[d])/bucketSize_;
        const scalar b = (centre[d] + reach - bucketOrigin_[d])/bucketSize_;
        if (b < 0 || a >= nBuckets_[d])
        {
            return;                 // no local cell there
        }
        i0[d] = max(label(std::floor(a)), label(0));
        i1[d] = min(label(std::floor(b)), nBuckets_[d] - 1);
    }
    // squared distance from the centre to bucket slab i along d
    const auto gap2 = [&](const direction d, const label i)
    {
        const scalar lo = bucketOrigin_[d] + i*bucketSize_;
        return slabGap2(centre[d], lo, lo + bucketSize_);
    };
    for (label k = i0[2]; k <= i1[2]; ++k)
    {
        const scalar gk = gap2(2, k);
        for (label j = i0[1]; j <= i1[1]; ++j)
        {
            const scalar gjk = gk + gap2(1, j);
            if (gjk >= reach2)
            {
                continue;
            }
            for (label i = i0[0]; i <= i1[0]; ++i)
            {
                if (gjk + gap2(0, i) >= reach2)
                {
                    continue;
                }
                const label bkt = bucketIndex(i, j, k);
                for (label n = bucketStart_[bkt]; n < bucketStart_[bkt + 1]; ++n)
                {
                    slots.append(n);
                }
            }
        }
    }
}


// ************************************************************************* //

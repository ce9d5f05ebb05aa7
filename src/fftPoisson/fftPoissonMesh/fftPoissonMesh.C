/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/fftPoissonMesh/fftPoissonMesh.C
  (equation numbers: doc/pressureSolver.md)
\*---------------------------------------------------------------------------*/

#include "fftPoissonMesh.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "Switch.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fftPoissonMesh, 0);
}

namespace
{
    const char* const dirName[3] = {"x", "y", "z"};

    // What every refusal ends with
    const char* const useInstead =
        "    Use a general solver instead, e.g. in system/fvSolution\n"
        "        p { solver GAMG; smoother DIC; tolerance 1e-8; relTol 0.01; }\n"
        "    (see doc/pressureSolver.md, 'Limits')";
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fftPoissonMesh::decompositionError
(
    const word& solverName,
    const word& fieldName,
    const std::string& why
) const
{
    const label nProcs = Pstream::nProcs();
    FatalErrorInFunction
        << "solver " << solverName << ": " << why.c_str() << ".\n"
        << "    The x-z FFTs need whole x-z planes on every rank (y slabs):"
        << " decompose with\n"
        << "        method simple; coeffs { n (1 " << nProcs << " 1); }"
        << "   in system/decomposeParDict,\n"
        << "    with " << nProcs << " dividing the number of cells in y"
        << (Ny_ ? " (Ny = " + std::to_string(Ny_) + ")" : std::string()).c_str()
        << ",\n    or allow the extra all-to-all that gathers the planes"
        << " with 'redistribute yes;' in the solvers/" << fieldName
        << " entry.\n" << useInstead << exit(FatalError);
}


void Foam::fftPoissonMesh::checkPatches
(
    const word& solverName,
    const word& fieldName,
    const bool redistribute
) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];

        // Processor patches, processorCyclic included: the decomposition
        // check (whole x-z planes per rank) comes after the grid is known
        if (isA<processorPolyPatch>(pp))
        {
            continue;
        }
        if (isA<emptyPolyPatch>(pp) || isA<wedgePolyPatch>(pp))
        {
            FatalErrorInFunction
                << "solver " << solverName << ": patch " << pp.name()
                << " is of type " << pp.type()
                << ": 2-D and axisymmetric meshes are not supported;"
                << " the FFT solver needs a 3-D box periodic in x and z.\n"
                << useInstead << exit(FatalError);
        }

        // The direction the patch faces: the largest summed |Sf| component
        // (over all ranks: the patch may have no face here)
        vector sumMag(Zero);
        forAll(pp, facei)
        {
            sumMag += cmptMag(pp.faceAreas()[facei]);
        }
        reduce(sumMag, sumOp<vector>());
        if (cmptMax(sumMag) <= 0)
        {
            continue;       // an empty patch carries nothing
        }
        direction dir = 0;
        for (direction d = 1; d < 3; ++d)
        {
            if (sumMag[d] > sumMag[dir]) dir = d;
        }

        const bool cyclic = isA<cyclicPolyPatch>(pp);

        if (dir != 1 && !cyclic)
        {
            FatalErrorInFunction
                << "solver " << solverName << ": patch " << pp.name()
                << " (type " << pp.type() << ") is normal to "
                << dirName[dir] << " but is not a cyclic patch:"
                << " the FFT solver needs x and z periodic (type cyclic in"
                << " constant/polyMesh/boundary or blockMeshDict).\n"
                << useInstead << exit(FatalError);
        }
        if (dir == 1 && pp.coupled())
        {
            FatalErrorInFunction
                << "solver " << solverName << ": patch " << pp.name()
                << " (type " << pp.type() << ") is normal to y and"
                << " coupled: y must be bounded by walls"
                << " (zero-gradient pressure) for the tridiagonal solve in"
                << " y.\n" << useInstead << exit(FatalError);
        }
    }
}


void Foam::fftPoissonMesh::exchange
(
    const double* send, const std::vector<int>& sc, const std::vector<int>& so,
    double* recv, const std::vector<int>& rc, const std::vector<int>& ro
) const
{
    const label n = sc.size();
    List<int> scB(n), soB(n), rcB(n), roB(n);
    const int b = sizeof(double);
    for (label p = 0; p < n; ++p)
    {
        scB[p] = sc[p]*b; soB[p] = so[p]*b;
        rcB[p] = rc[p]*b; roB[p] = ro[p]*b;
    }
    UPstream::allToAll
    (
        reinterpret_cast<const char*>(send), scB, soB,
        reinterpret_cast<char*>(recv), rcB, roB,
        UPstream::worldComm
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

void Foam::fftPoissonMesh::findSpacing(const word& solverName)
{
    // The extent of every cell, from its points
    const fvMesh& mesh = this->mesh_;
    const pointField& pts = mesh.points();
    const faceList& faces = mesh.faces();
    const cellList& cells = mesh.cells();
    vector hMin(vector::uniform(GREAT)), hMax(vector::uniform(-GREAT));
    forAll(cells, celli)
    {
        vector lo(vector::uniform(GREAT)), hi(vector::uniform(-GREAT));
        for (const label facei : cells[celli])
        {
            for (const label pointi : faces[facei])
            {
                lo = min(lo, pts[pointi]);
                hi = max(hi, pts[pointi]);
            }
        }
        const vector ext = hi - lo;
        hMin = min(hMin, ext);
        hMax = max(hMax, ext);
    }
    reduce(hMin, minOp<vector>());
    reduce(hMax, maxOp<vector>());

    for (direction d = 0; d < 3; ++d)
    {
        if (hMax[d] - hMin[d] > 1e-6*hMin[d])
        {
            FatalErrorInFunction
                << "solver " << solverName << ": the mesh is not uniform in "
                << dirName[d] << ": cell widths from " << hMin[d] << " to "
                << hMax[d] << " m. The FFT solver's eigenvalues (eq. (3) of"
                << " doc/pressureSolver.md) need one spacing per direction"
                << " (blockMesh: simpleGrading (1 1 1)).\n"
                << useInstead << exit(FatalError);
        }
    }
    h_ = 0.5*(hMin + hMax);
}


Foam::vector Foam::fftPoissonMesh::findGridSize(const word& solverName)
{
    const fvMesh& mesh = this->mesh_;
    const volVectorField& C = mesh.C();
    const vector cMin(gMin(C.primitiveField())), cMax(gMax(C.primitiveField()));
    label N[3];
    for (direction d = 0; d < 3; ++d)
    {
        N[d] = label(std::round((cMax[d] - cMin[d])/h_[d])) + 1;
    }
    Nx_ = N[0]; Ny_ = N[1]; Nz_ = N[2];

    const label nGlobal = returnReduce(mesh.nCells(), sumOp<label>());
    if (nGlobal != nTotal())
    {
        FatalErrorInFunction
            << "solver " << solverName << ": " << nGlobal << " cells, but"
            << " the box spanned by the cell centres holds " << Nx_ << " x "
            << Ny_ << " x " << Nz_ << " = " << nTotal() << " cells of size "
            << h_ << ": not a full Cartesian box (holes, refinement or a"
            << " non-hex mesh).\n" << useInstead << exit(FatalError);
    }
    return cMin;
}


Foam::fftPoissonMesh::latticeIndices Foam::fftPoissonMesh::findLatticeIndices
(
    const word& solverName,
    const vector& cMin
) const
{
    const volVectorField& C = this->mesh_.C();
    const label N[3] = {Nx_, Ny_, Nz_};
    latticeIndices ijkOf{labelList(C.size()), labelList(C.size()), labelList(C.size())};
    labelList& I = ijkOf.I;
    labelList& J = ijkOf.J;
    labelList& K = ijkOf.K;
    forAll(C, celli)
    {
        label ijk[3];
        for (direction d = 0; d < 3; ++d)
        {
            const scalar s = (C[celli][d] - cMin[d])/h_[d];
            ijk[d] = label(std::round(s));
            if (mag(s - ijk[d]) > 1e-3 || ijk[d] < 0 || ijk[d] >= N[d])
            {
                FatalErrorInFunction
                    << "solver " << solverName << ": cell " << celli
                    << " centre " << C[celli] << " is off the uniform"
                    << " lattice in " << dirName[d] << " (h = " << h_[d]
                    << ").\n" << useInstead << exit(FatalError);
            }
        }
        I[celli] = ijk[0]; J[celli] = ijk[1]; K[celli] = ijk[2];
    }
    return ijkOf;
}


bool Foam::fftPoissonMesh::useDecompositionSlabs
(
    const latticeIndices& ijk,
    std::vector<int>& jStart,
    std::vector<int>& nj
)
{
    const labelList& J = ijk.J;
    // Does this rank hold whole, contiguous x-z planes?
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    label jLo = labelMax, jHi = -1;
    for (const label j : J)
    {
        jLo = min(jLo, j);
        jHi = max(jHi, j);
    }
    bool aligned = true;
    if (J.size())
    {
        labelList perPlane(jHi - jLo + 1, 0);
        forAll(J, celli)
        {
            ++perPlane[J[celli] - jLo];
        }
        for (const label n : perPlane)
        {
            if (n != Nx_*Nz_) aligned = false;
        }
    }
    reduce(aligned, andOp<bool>());
    if (!aligned)
    {
        return false;
    }

    labelList starts(nProcs, 0), counts(nProcs, 0);
    if (J.size())
    {
        starts[me] = jLo;
        counts[me] = jHi - jLo + 1;
    }
    Pstream::gatherList(starts);
    Pstream::scatterList(starts);
    Pstream::gatherList(counts);
    Pstream::scatterList(counts);
    for (label p = 0; p < nProcs; ++p)
    {
        jStart[p] = starts[p];
        nj[p] = counts[p];
    }
    forAll(J, celli)
    {
        slabIndex_[celli] =
            ((J[celli] - jLo)*Nx_ + ijk.I[celli])*Nz_ + ijk.K[celli];
    }
    return true;
}


void Foam::fftPoissonMesh::redistributeSlabs
(
    const latticeIndices& ijk,
    std::vector<int>& jStart,
    std::vector<int>& nj
)
{
    const labelList& J = ijk.J;
    // Balanced slabs; each cell travels to the rank of its plane
    const label nProcs = Pstream::nProcs();
    const label nCells = J.size();
    redistributed_ = true;
    int j0 = 0;
    for (label p = 0; p < nProcs; ++p)
    {
        nj[p] = Ny_/nProcs + (p < Ny_ % nProcs ? 1 : 0);
        jStart[p] = j0;
        j0 += nj[p];
    }
    labelList planeOwner(Ny_);
    for (label p = 0; p < nProcs; ++p)
    {
        for (int j = jStart[p]; j < jStart[p] + nj[p]; ++j)
        {
            planeOwner[j] = p;
        }
    }

    sendCounts_.assign(nProcs, 0);
    forAll(J, celli)
    {
        ++sendCounts_[planeOwner[J[celli]]];
    }
    sendOffsets_.assign(nProcs, 0);
    for (label p = 1; p < nProcs; ++p)
    {
        sendOffsets_[p] = sendOffsets_[p - 1] + sendCounts_[p - 1];
    }

    // slabIndex_: the cell's place in the send buffer; what travels
    // once now is its place in the destination slab
    std::vector<int> fill(sendOffsets_);
    std::vector<double> targetSend(nCells);
    forAll(J, celli)
    {
        const label p = planeOwner[J[celli]];
        slabIndex_[celli] = fill[p]++;
        targetSend[slabIndex_[celli]] =
            ((J[celli] - jStart[p])*Nx_ + ijk.I[celli])*Nz_ + ijk.K[celli];
    }

    {
        labelList sc(nProcs), rc(nProcs);
        for (label p = 0; p < nProcs; ++p) sc[p] = sendCounts_[p];
        UPstream::allToAll(sc, rc, UPstream::worldComm);
        recvCounts_.assign(nProcs, 0);
        recvOffsets_.assign(nProcs, 0);
        for (label p = 0; p < nProcs; ++p)
        {
            recvCounts_[p] = rc[p];
            if (p) recvOffsets_[p] = recvOffsets_[p - 1] + rc[p - 1];
        }
    }
    const label nRecv = recvOffsets_.back() + recvCounts_.back();
    // Slab positions travel as doubles: exact below 2^53
    std::vector<double> targetRecv(nRecv);
    exchange
    (
        targetSend.data(), sendCounts_, sendOffsets_,
        targetRecv.data(), recvCounts_, recvOffsets_
    );
    recvSlabIndex_.setSize(nRecv);
    forAll(recvSlabIndex_, n)
    {
        recvSlabIndex_[n] = label(targetRecv[n]);
    }
    sendBuf_.resize(nCells);
    recvBuf_.resize(nRecv);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fftPoissonMesh::fftPoissonMesh
(
    const fvMesh& mesh,
    const dictionary& controls,
    const word& fieldName
)
:
    MeshObject<fvMesh, TopologicalMeshObject, fftPoissonMesh>(mesh),
    Nx_(0), Ny_(0), Nz_(0),
    h_(Zero),
    slabIndex_(mesh.nCells(), -1),
    redistributed_(false)
{
    const word solverName =
        controls.lookupOrDefault<word>("solver", "FFTPCG")
      + " (system/fvSolution, solvers/" + fieldName + ")";

    const bool redistribute =
        controls.lookupOrDefault<Switch>("redistribute", false);

    const word plannerName =
        controls.lookupOrDefault<word>("fftwPlanner", "estimate");
    fftPoisson::channelPoisson::planner plan =
        fftPoisson::channelPoisson::planner::estimate;
    if (plannerName == "measure")
    {
        plan = fftPoisson::channelPoisson::planner::measure;
    }
    else if (plannerName != "estimate")
    {
        FatalIOErrorInFunction(controls)
            << "solver " << solverName << ": fftwPlanner " << plannerName
            << " is not one of (estimate measure)" << exit(FatalIOError);
    }

    checkPatches(solverName, fieldName, redistribute);

    // 1. Uniform spacing, 2. grid size from the span of the cell centres,
    // 3. (i, j, k) of every cell from its centre: eq. (2)
    findSpacing(solverName);
    const vector cMin(findGridSize(solverName));
    const latticeIndices ijk(findLatticeIndices(solverName, cMin));

    // 4. y slabs: as decomposed, or redistributed
    const label nProcs = Pstream::nProcs();
    std::vector<int> jStart(nProcs, 0), nj(nProcs, 0);
    if (!useDecompositionSlabs(ijk, jStart, nj))
    {
        if (!redistribute)
        {
            decompositionError
            (
                solverName, fieldName,
                "the decomposition does not give every rank whole x-z planes"
            );
        }
        redistributeSlabs(ijk, jStart, nj);
    }

    fftPoisson::allToAllFunction a2a =
        [](const char* s, const std::vector<int>& sc,
           const std::vector<int>& so, char* r,
           const std::vector<int>& rc, const std::vector<int>& ro)
        {
            List<int> scL(sc.size()), soL(so.size()), rcL(rc.size()),
                roL(ro.size());
            forAll(scL, p)
            {
                scL[p] = sc[p]; soL[p] = so[p]; rcL[p] = rc[p]; roL[p] = ro[p];
            }
            UPstream::allToAll(s, scL, soL, r, rcL, roL, UPstream::worldComm);
        };

    kernel_.reset
    (
        new fftPoisson::channelPoisson
        (
            Nx_, Ny_, Nz_, Pstream::myProcNo(), nProcs, jStart, nj,
            (nProcs > 1 ? a2a : fftPoisson::allToAllFunction()), plan
        )
    );
    slab_.resize(kernel_->slabSize());

    Info<< "fftPoisson: " << Nx_ << " x " << Ny_ << " x " << Nz_
        << " uniform grid, h = " << h_ << ", periodic x z, walls y";
    if (nProcs > 1)
    {
        Info<< ", y slabs on " << nProcs << " ranks"
            << (redistributed_ ? " (redistributed: decomposition is not"
                " y slabs)" : "");
    }
    Info<< ", FFTW planner " << plannerName << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::fftPoissonMesh::faceGeometry(const direction dir) const
{
    // Face area over centre distance of a face normal to dir
    const direction d1 = (dir + 1) % 3, d2 = (dir + 2) % 3;
    return h_[d1]*h_[d2]/h_[dir];
}


const Foam::List<Foam::direction>& Foam::fftPoissonMesh::faceDirections() const
{
    const label nFaces = mesh().nInternalFaces();
    if (faceDirection_.size() != nFaces)
    {
        const surfaceVectorField& Sf = mesh().Sf();
        faceDirection_.setSize(nFaces);
        forAll(faceDirection_, facei)
        {
            const vector& s = Sf[facei];
            direction dir = 0;
            for (direction d = 1; d < 3; ++d)
            {
                if (mag(s[d]) > mag(s[dir])) dir = d;
            }
            faceDirection_[facei] = dir;
        }
    }
    return faceDirection_;
}


void Foam::fftPoissonMesh::solve
(
    const vector& a,
    const scalar shift,
    const UList<solveScalar>& r,
    UList<solveScalar>& z
) const
{
    kernel_->setCoefficients(a.x(), a.y(), a.z(), shift);

    if (!redistributed_)
    {
        forAll(r, celli)
        {
            slab_[slabIndex_[celli]] = r[celli];
        }
        kernel_->solve(slab_.data());
        forAll(z, celli)
        {
            z[celli] = slab_[slabIndex_[celli]];
        }
        return;
    }

    forAll(r, celli)
    {
        sendBuf_[slabIndex_[celli]] = r[celli];
    }
    exchange
    (
        sendBuf_.data(), sendCounts_, sendOffsets_,
        recvBuf_.data(), recvCounts_, recvOffsets_
    );
    forAll(recvSlabIndex_, n)
    {
        slab_[recvSlabIndex_[n]] = recvBuf_[n];
    }

    kernel_->solve(slab_.data());

    forAll(recvSlabIndex_, n)
    {
        recvBuf_[n] = slab_[recvSlabIndex_[n]];
    }
    exchange
    (
        recvBuf_.data(), recvCounts_, recvOffsets_,
        sendBuf_.data(), sendCounts_, sendOffsets_
    );
    forAll(z, celli)
    {
        z[celli] = sendBuf_[slabIndex_[celli]];
    }
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/fftPoissonMesh/fftPoissonMesh.H

Class
    Foam::fftPoissonMesh

Description
    The mesh side of the FFT pressure solver, built once per mesh and kept
    on it (MeshObject): checks that the mesh is what the direct solver can
    handle, gives every cell its grid index (i, j, k) from its centre (not
    from the cell order, which renumberMesh and decomposePar change), and
    owns the FFTW kernel (fftPoisson::channelPoisson).

    What it accepts, else FatalError naming the cause and what to use
    instead (solver GAMG, or the decomposition it needs):
      - a uniform Cartesian hex mesh (every cell hx x hy x hz);
      - cyclic patches on the faces normal to x and z, non-coupled patches
        (walls) normal to y;
      - in parallel: y slabs, i.e. every rank holds whole x-z planes
        (decomposePar simple, n (1 N 1), with N dividing Ny), or any other
        decomposition with `redistribute yes;` (one more all-to-all per
        solve that gathers the planes).

    Its solve() is the pseudo-inverse of the constant-coefficient operator
    (doc/pressureSolver.md, eqs. (1)-(5)); FFTPreconditioner scales it and
    adds the pressure reference.

\*---------------------------------------------------------------------------*/

#ifndef fftPoissonMesh_H
#define fftPoissonMesh_H

#include "MeshObject.H"
#include "fvMesh.H"
#include "channelPoisson.H"

#include <memory>
#include <vector>

namespace Foam
{

class fftPoissonMesh
:
    public MeshObject<fvMesh, TopologicalMeshObject, fftPoissonMesh>
{
    // Private data

        //- Global grid size and spacing
        label Nx_, Ny_, Nz_;
        vector h_;

        //- Position of each local cell in this rank's slab
        //  (aligned decomposition) or in the send buffer (redistributed)
        labelList slabIndex_;

        //- Redistribution (non-slab decomposition): the cells go to the
        //  rank of their plane and come back
        bool redistributed_;
        std::vector<int> sendCounts_, sendOffsets_;   // in values
        std::vector<int> recvCounts_, recvOffsets_;
        labelList recvSlabIndex_;                     // received -> slab

        //- The axis each internal face is normal to (the largest component
        //  of its area vector), made on first use (faceDirections)
        mutable List<direction> faceDirection_;

        mutable std::unique_ptr<fftPoisson::channelPoisson> kernel_;
        mutable std::vector<double> slab_, sendBuf_, recvBuf_;


    // Private Member Functions

        void checkPatches
        (
            const word& solverName,
            const word& fieldName,
            const bool redistribute
        ) const;

        //- FatalError for a decomposition that is not y slabs
        void decompositionError
        (
            const word& solverName,
            const word& fieldName,
            const std::string& why
        ) const;

        void exchange
        (
            const double* send, const std::vector<int>& sc,
            const std::vector<int>& so,
            double* recv, const std::vector<int>& rc,
            const std::vector<int>& ro
        ) const;

        // Set-up steps of the constructor

            //- 1. The uniform spacing h_, from the cells' extents
            void findSpacing(const word& solverName);

            //- 2. Nx_, Ny_, Nz_ from the span of the cell centres (a full
            //  Cartesian box); returns the smallest centre
            vector findGridSize(const word& solverName);

            //- Lattice indices (i, j, k) of the local cells
            struct latticeIndices
            {
                labelList I, J, K;
            };

            //- 3. The lattice indices of every local cell
            latticeIndices findLatticeIndices
            (
                const word& solverName,
                const vector& cMin
            ) const;

            //- 4a. The slabs (first plane, planes per rank) as decomposed,
            //  when every rank holds whole, contiguous x-z planes (on all
            //  ranks; false otherwise)
            bool useDecompositionSlabs
            (
                const latticeIndices&,
                std::vector<int>& jStart,
                std::vector<int>& nj
            );

            //- 4b. Balanced slabs; every cell travels to its plane's rank
            void redistributeSlabs
            (
                const latticeIndices&,
                std::vector<int>& jStart,
                std::vector<int>& nj
            );


public:

    TypeName("fftPoissonMesh");


    // Constructors

        //- Construct for the mesh; controls: the solver dictionary
        //  (keywords redistribute, fftwPlanner), read the first time
        fftPoissonMesh
        (
            const fvMesh& mesh,
            const dictionary& controls,
            const word& fieldName
        );


    //- Destructor
    virtual ~fftPoissonMesh() = default;


    // Member Functions

        label Nx() const { return Nx_; }
        label Ny() const { return Ny_; }
        label Nz() const { return Nz_; }
        label nTotal() const { return Nx_*Ny_*Nz_; }

        //- Cell size
        const vector& h() const { return h_; }

        //- Geometric face coefficient |Sf|/|d| of the faces normal to dir
        scalar faceGeometry(const direction dir) const;

        //- The axis each internal face is normal to (FFTPreconditioner's
        //  scale reads it in every solve; the mesh does not change)
        const List<direction>& faceDirections() const;

        //- z = pseudo-inverse of the operator with face coefficients a
        //  (per direction) and the diagonal shift (eq. (1)) applied to r
        void solve
        (
            const vector& a,
            const scalar shift,
            const UList<solveScalar>& r,
            UList<solveScalar>& z
        ) const;

        const fftPoisson::stageTimes& times() const { return kernel_->times(); }
};

} // End namespace Foam

#endif

/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/kernel/channelPoisson.H

Class
    fftPoisson::channelPoisson

Description
    Direct solver of the 7-point finite-volume Poisson operator on a uniform
    Nx x Ny x Nz box, periodic in x and z, zero-gradient walls in y
    (doc/pressureSolver.md, equations (1)-(6)):

        ax (u[i+1] - 2u[i] + u[i-1]) + az (u[k+1] - 2u[k] + u[k-1])
      + ay (u[j+1] - u[j]) - ay (u[j] - u[j-1])   (wall rows: one neighbour)
      + shift u                                    = f

    Real-to-complex FFTs in the periodic x and z diagonalise the operator
    (eigenvalue lambda(kx,kz) = 2 ax (cos(2 pi kx/Nx) - 1)
                             + 2 az (cos(2 pi kz/Nz) - 1), eq. (3)),
    which leaves one tridiagonal system in y per wavenumber pair, solved
    with the Thomas algorithm (eq. (4)).  With shift == 0 the (0,0) mode is
    singular (Neumann in y): it is solved as the pseudo-inverse, i.e. the
    mean of the right-hand side is removed and the zero-mean solution is
    returned (eq. (5)); callers add the constant the pressure reference
    fixes.

    Parallel: y slabs.  Rank p holds the whole x-z planes j in
    [jStart[p], jStart[p] + nj[p]); the x-z FFTs are local.  The y solves
    need all j of a wavenumber pair, so the spectral planes are transposed
    with one all-to-all into "pencils" (rank p holds all j of the modes
    [mStart[p], mStart[p+1])), solved, and transposed back.

    Pure C++11 + FFTW: no OpenFOAM, no MPI.  The all-to-all is passed in
    (OpenFOAM's UPstream::allToAll, or MPI_Alltoallv in the unit tests).

    Storage of a slab: u[(jl*Nx + i)*Nz + k], jl = j - jStart[rank].

\*---------------------------------------------------------------------------*/

#ifndef fftPoisson_channelPoisson_H
#define fftPoisson_channelPoisson_H

#include <complex>
#include <functional>
#include <vector>

namespace fftPoisson
{

//- Byte all-to-all (MPI_Alltoallv semantics): counts/offsets in bytes
typedef std::function
<
    void
    (
        const char* send, const std::vector<int>& sendCounts,
        const std::vector<int>& sendOffsets,
        char* recv, const std::vector<int>& recvCounts,
        const std::vector<int>& recvOffsets
    )
> allToAllFunction;


//- Accumulated wall-clock seconds per stage of solve()
struct stageTimes
{
    double fft = 0;         //- forward + backward x-z FFTs
    double transpose = 0;   //- packing + all-to-all + unpacking (both ways)
    double tridiagonal = 0; //- the Thomas solves in y
    long solves = 0;
};


class channelPoisson
{
public:

    //- Planner: FFTW_ESTIMATE (reproducible, instant) or FFTW_MEASURE
    enum class planner { estimate, measure };

private:

    int Nx_, Ny_, Nz_, Nzc_;        // Nzc_ = Nz/2 + 1 (r2c half spectrum)
    int rank_, nProcs_;
    std::vector<int> jStart_, nj_;   // slab of each rank
    std::vector<int> mStart_;        // pencil of each rank (size nProcs+1)
    allToAllFunction allToAll_;

    double ax_ = 1, ay_ = 1, az_ = 1, shift_ = 0;
    std::vector<double> lambdaX_, lambdaZ_;  // eq. (3), per kx and kz

    // FFTW buffers (fftw_malloc: aligned, so plans stay valid) and plans
    double* real_ = nullptr;
    std::complex<double>* spec_ = nullptr;
    void* forward_ = nullptr;
    void* backward_ = nullptr;

    std::vector<std::complex<double>> pencil_, sendBuf_, recvBuf_;
    std::vector<double> cPrime_;     // Thomas scratch
    mutable stageTimes times_;

    int nModesLocal() const { return mStart_[rank_ + 1] - mStart_[rank_]; }

    void toPencils();
    void fromPencils();
    void solveTridiagonal();

public:

    //- Construct for the global grid; jStart/nj: slab of every rank
    //  (any order, must tile [0, Ny)); allToAll may be empty when nProcs==1
    channelPoisson
    (
        int Nx, int Ny, int Nz,
        int rank, int nProcs,
        const std::vector<int>& jStart, const std::vector<int>& nj,
        allToAllFunction allToAll,
        planner plan = planner::estimate
    );

    ~channelPoisson();

    channelPoisson(const channelPoisson&) = delete;
    channelPoisson& operator=(const channelPoisson&) = delete;

    //- Face coefficients per direction (for a uniform mesh and coefficient
    //  gamma: ax = gamma hy hz/hx, ...) and a constant diagonal shift
    void setCoefficients(double ax, double ay, double az, double shift);

    //- Number of values in this rank's slab: nj[rank]*Nx*Nz
    long slabSize() const { return long(nj_[rank_])*Nx_*Nz_; }

    int jStart() const { return jStart_[rank_]; }
    int nj() const { return nj_[rank_]; }

    //- In place: the right-hand side f in, the solution u out (eq. (1));
    //  collective (every rank calls it, also those with nj == 0)
    void solve(double* slab);

    //- y-x-z operator itself (for tests): Au of the slab u, same layout;
    //  serial only (needs no halo)
    void apply(const double* u, double* Au) const;

    const stageTimes& times() const { return times_; }
    void resetTimes() { times_ = stageTimes(); }
};

} // End namespace fftPoisson

#endif

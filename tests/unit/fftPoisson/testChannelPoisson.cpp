// Unit test of src/fftPoisson/kernel/channelPoisson (no OpenFOAM):
// manufactured discrete solution u, f = A u with the 7-point operator
// (channelPoisson::apply, written independently of the FFT path), then
// solve(f) must return u to 1e-10 relative (doc/pressureSolver.md, eq. (1)).
//
//   testChannelPoisson              serial and the MPI ranks it runs on
//   testChannelPoisson -bench Nx Ny Nz reps
//                                   time of one exact solve (serial)
//
// Cases: anisotropic coefficients, odd and even sizes, Ny = 1 and 2, shift
// 0 (singular: the zero-mean u) and shift != 0; in parallel uneven slabs
// given to the ranks in reverse order, and a rank with no plane.

#include "channelPoisson.H"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using fftPoisson::channelPoisson;

static int rank = 0, nProcs = 1;

static void mpiAllToAll
(
    const char* send, const std::vector<int>& sc, const std::vector<int>& so,
    char* recv, const std::vector<int>& rc, const std::vector<int>& ro
)
{
    MPI_Alltoallv
    (
        const_cast<char*>(send), const_cast<int*>(sc.data()),
        const_cast<int*>(so.data()), MPI_BYTE,
        recv, const_cast<int*>(rc.data()), const_cast<int*>(ro.data()),
        MPI_BYTE, MPI_COMM_WORLD
    );
}

// Max |u_solved - u| / max |u| over all ranks
static double runCase
(
    int Nx, int Ny, int Nz, double ax, double ay, double az, double shift,
    bool emptyRank, unsigned seed
)
{
    // The global problem, identical on every rank
    const size_t N = size_t(Nx)*Ny*Nz;
    std::vector<double> u(N), f(N);
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> dist(-1, 1);
    for (double& v : u) v = dist(gen);
    if (shift == 0)
    {
        // Singular operator: the solver returns the zero-mean solution
        double mean = 0;
        for (double v : u) mean += v;
        mean /= double(N);
        for (double& v : u) v -= mean;
    }
    {
        channelPoisson serialOp
        (
            Nx, Ny, Nz, 0, 1, {0}, {Ny}, fftPoisson::allToAllFunction()
        );
        serialOp.setCoefficients(ax, ay, az, shift);
        serialOp.apply(u.data(), f.data());
    }

    // Slabs: uneven, given to the ranks in reverse order; optionally the
    // last rank gets none
    std::vector<int> nj(nProcs, 0), jStart(nProcs, 0);
    const int nUse = (emptyRank && nProcs > 1 ? nProcs - 1 : nProcs);
    for (int p = 0; p < nUse; ++p)
    {
        nj[p] = Ny/nUse + (p < Ny % nUse ? 1 : 0);
    }
    int j0 = 0;
    for (int p = nProcs - 1; p >= 0; --p)
    {
        jStart[p] = j0;
        j0 += nj[p];
    }

    channelPoisson solver
    (
        Nx, Ny, Nz, rank, nProcs, jStart, nj, mpiAllToAll
    );
    solver.setCoefficients(ax, ay, az, shift);

    std::vector<double> slab
    (
        f.begin() + size_t(jStart[rank])*Nx*Nz,
        f.begin() + size_t(jStart[rank] + nj[rank])*Nx*Nz
    );
    solver.solve(slab.data());

    double err = 0, umax = 0;
    for (size_t n = 0; n < slab.size(); ++n)
    {
        err = std::max(err, std::abs(slab[n] - u[size_t(jStart[rank])*Nx*Nz + n]));
    }
    for (double v : u) umax = std::max(umax, std::abs(v));
    double gerr = 0;
    MPI_Allreduce(&err, &gerr, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return gerr/umax;
}

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &nProcs);

    if (argc == 6 && std::string(argv[1]) == "-bench")
    {
        const int Nx = std::atoi(argv[2]), Ny = std::atoi(argv[3]);
        const int Nz = std::atoi(argv[4]), reps = std::atoi(argv[5]);
        std::vector<int> jStart(nProcs), nj(nProcs);
        int j0 = 0;
        for (int p = 0; p < nProcs; ++p)
        {
            nj[p] = Ny/nProcs + (p < Ny % nProcs ? 1 : 0);
            jStart[p] = j0; j0 += nj[p];
        }
        channelPoisson solver(Nx, Ny, Nz, rank, nProcs, jStart, nj, mpiAllToAll);
        solver.setCoefficients(1, 1, 1, 0);
        std::vector<double> slab(solver.slabSize());
        std::mt19937 gen(1);
        std::uniform_real_distribution<double> dist(-1, 1);
        for (double& v : slab) v = dist(gen);
        solver.solve(slab.data());      // warm-up (first touch)
        solver.resetTimes();
        MPI_Barrier(MPI_COMM_WORLD);
        const auto t0 = std::chrono::steady_clock::now();
        for (int r = 0; r < reps; ++r) solver.solve(slab.data());
        MPI_Barrier(MPI_COMM_WORLD);
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()/reps;
        if (rank == 0)
        {
            const auto& s = solver.times();
            std::printf
            (
                "{\"Nx\": %d, \"Ny\": %d, \"Nz\": %d, \"ranks\": %d, \"reps\": %d, "
                "\"secondsPerSolve\": %.6f, \"fftSeconds\": %.6f, "
                "\"transposeSeconds\": %.6f, \"tridiagonalSeconds\": %.6f}\n",
                Nx, Ny, Nz, nProcs, reps, t, s.fft/reps, s.transpose/reps,
                s.tridiagonal/reps
            );
        }
        MPI_Finalize();
        return 0;
    }

    struct testCase
    {
        int Nx, Ny, Nz; double ax, ay, az, shift; bool emptyRank;
    };
    const std::vector<testCase> cases =
    {
        {16, 12, 16, 1, 1, 1, 0, false},
        {12, 9, 10, 0.7, 2.3, 1.4, 0, false},     // anisotropic, odd Ny
        {15, 7, 9, 1, 1, 1, 0, false},            // odd Nx, Nz
        {8, 6, 8, 1, 1, 1, -0.3, false},          // shifted: no null space
        {8, 1, 6, 1, 1, 1, 0, false},             // one plane
        {6, 2, 4, 1, 0.5, 1, 0, false},
        {10, 11, 6, -1.5, -1.5, -1.5, 0, false},  // negative (OpenFOAM's sign)
        {12, 9, 10, 0.7, 2.3, 1.4, 0, true},      // a rank without planes
    };

    int failures = 0;
    unsigned seed = 1;
    for (const testCase& c : cases)
    {
        if (c.Ny < nProcs - (c.emptyRank ? 1 : 0)) continue;
        const double err =
            runCase(c.Nx, c.Ny, c.Nz, c.ax, c.ay, c.az, c.shift, c.emptyRank, seed++);
        const bool ok = (err < 1e-10);
        failures += !ok;
        if (rank == 0)
        {
            std::printf
            (
                "%s %dx%dx%d a=(%g %g %g) shift=%g emptyRank=%d ranks=%d: "
                "max relative error %.3e\n",
                ok ? "PASS" : "FAIL", c.Nx, c.Ny, c.Nz, c.ax, c.ay, c.az,
                c.shift, int(c.emptyRank), nProcs, err
            );
        }
    }

    MPI_Finalize();
    return failures ? 1 : 0;
}

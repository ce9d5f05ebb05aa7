/*---------------------------------------------------------------------------*\
  suspensionFoam: src/fftPoisson/kernel/channelPoisson.C
  (equation numbers: doc/pressureSolver.md)
\*---------------------------------------------------------------------------*/

#include "channelPoisson.H"

#include <fftw3.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace
{
    typedef std::chrono::steady_clock clockType;

    double seconds(clockType::time_point t0)
    {
        return std::chrono::duration<double>(clockType::now() - t0).count();
    }

    const double pi = 3.14159265358979323846;
}


fftPoisson::channelPoisson::channelPoisson
(
    int Nx, int Ny, int Nz,
    int rank, int nProcs,
    const std::vector<int>& jStart, const std::vector<int>& nj,
    allToAllFunction allToAll,
    planner plan
)
:
    Nx_(Nx), Ny_(Ny), Nz_(Nz), Nzc_(Nz/2 + 1),
    rank_(rank), nProcs_(nProcs),
    jStart_(jStart), nj_(nj),
    mStart_(nProcs + 1, 0),
    allToAll_(allToAll)
{
    if (Nx < 1 || Ny < 1 || Nz < 1)
    {
        throw std::invalid_argument("channelPoisson: grid sizes must be >= 1");
    }
    if (int(jStart.size()) != nProcs || int(nj.size()) != nProcs)
    {
        throw std::invalid_argument("channelPoisson: one slab per rank");
    }
    if (nProcs > 1 && !allToAll_)
    {
        throw std::invalid_argument("channelPoisson: no all-to-all given");
    }
    {
        // The slabs must tile [0, Ny) exactly once
        std::vector<int> owner(Ny, -1);
        for (int p = 0; p < nProcs; ++p)
        {
            for (int j = jStart[p]; j < jStart[p] + nj[p]; ++j)
            {
                if (j < 0 || j >= Ny || owner[j] != -1)
                {
                    throw std::invalid_argument
                    (
                        "channelPoisson: slabs overlap or leave [0, Ny)"
                    );
                }
                owner[j] = p;
            }
        }
        for (int j = 0; j < Ny; ++j)
        {
            if (owner[j] < 0)
            {
                throw std::invalid_argument
                (
                    "channelPoisson: plane j = " + std::to_string(j)
                  + " is on no rank"
                );
            }
        }
    }

    // Pencils: the Nx*Nzc wavenumber pairs split as evenly as possible
    const int M = Nx_*Nzc_;
    for (int p = 0; p < nProcs; ++p)
    {
        mStart_[p + 1] = mStart_[p] + M/nProcs + (p < M % nProcs ? 1 : 0);
    }

    // Eigenvalues of the periodic second differences, eq. (3)
    lambdaX_.resize(Nx_);
    lambdaZ_.resize(Nzc_);

    const int nl = nj_[rank_];
    const unsigned flags =
        (plan == planner::measure ? FFTW_MEASURE : FFTW_ESTIMATE);

    if (nl > 0)
    {
        real_ = static_cast<double*>
        (
            fftw_malloc(sizeof(double)*size_t(nl)*Nx_*Nz_)
        );
        spec_ = static_cast<std::complex<double>*>
        (
            fftw_malloc(sizeof(fftw_complex)*size_t(nl)*Nx_*Nzc_)
        );
        if (!real_ || !spec_)
        {
            throw std::runtime_error("channelPoisson: fftw_malloc failed");
        }

        // nl independent 2-D transforms of the x-z planes (k contiguous)
        int n[2] = {Nx_, Nz_};
        forward_ = fftw_plan_many_dft_r2c
        (
            2, n, nl,
            real_, nullptr, 1, Nx_*Nz_,
            reinterpret_cast<fftw_complex*>(spec_), nullptr, 1, Nx_*Nzc_,
            flags
        );
        backward_ = fftw_plan_many_dft_c2r
        (
            2, n, nl,
            reinterpret_cast<fftw_complex*>(spec_), nullptr, 1, Nx_*Nzc_,
            real_, nullptr, 1, Nx_*Nz_,
            flags
        );
        if (!forward_ || !backward_)
        {
            throw std::runtime_error("channelPoisson: FFTW planning failed");
        }
    }

    pencil_.resize(size_t(nModesLocal())*Ny_);
    if (nProcs_ > 1)
    {
        sendBuf_.resize(size_t(nl)*M);
        recvBuf_.resize(size_t(nModesLocal())*Ny_);
    }
    cPrime_.resize(Ny_);

    setCoefficients(1, 1, 1, 0);
}


fftPoisson::channelPoisson::~channelPoisson()
{
    if (forward_) fftw_destroy_plan(static_cast<fftw_plan>(forward_));
    if (backward_) fftw_destroy_plan(static_cast<fftw_plan>(backward_));
    if (real_) fftw_free(real_);
    if (spec_) fftw_free(spec_);
}


void fftPoisson::channelPoisson::setCoefficients
(
    double ax, double ay, double az, double shift
)
{
    ax_ = ax; ay_ = ay; az_ = az; shift_ = shift;

    // lambda = 2 a (cos(2 pi k/N) - 1): the eigenvalue of the periodic
    // second difference a (u[i+1] - 2u[i] + u[i-1]) for the Fourier mode
    // exp(2 pi I k i/N), eq. (3)
    for (int kx = 0; kx < Nx_; ++kx)
    {
        lambdaX_[kx] = 2*ax_*(std::cos(2*pi*kx/Nx_) - 1);
    }
    for (int kz = 0; kz < Nzc_; ++kz)
    {
        lambdaZ_[kz] = 2*az_*(std::cos(2*pi*kz/Nz_) - 1);
    }
}


void fftPoisson::channelPoisson::toPencils()
{
    const int M = Nx_*Nzc_;
    const int nl = nj_[rank_];
    const int m0 = mStart_[rank_];
    const int nm = nModesLocal();

    if (nProcs_ == 1)
    {
        for (int j = 0; j < Ny_; ++j)
        {
            const std::complex<double>* s = spec_ + size_t(j)*M;
            for (int m = 0; m < nm; ++m)
            {
                pencil_[size_t(m)*Ny_ + j] = s[m];
            }
        }
        return;
    }

    // Pack: to rank q, our planes x its modes, [jl][m - mStart[q]]
    std::vector<int> sc(nProcs_), so(nProcs_), rc(nProcs_), ro(nProcs_);
    const int b = int(sizeof(std::complex<double>));
    size_t pos = 0;
    for (int q = 0; q < nProcs_; ++q)
    {
        const int nq = mStart_[q + 1] - mStart_[q];
        so[q] = int(pos)*b;
        for (int jl = 0; jl < nl; ++jl)
        {
            const std::complex<double>* s = spec_ + size_t(jl)*M + mStart_[q];
            std::memcpy(&sendBuf_[pos], s, sizeof(std::complex<double>)*nq);
            pos += nq;
        }
        sc[q] = nl*nq*b;
    }
    pos = 0;
    for (int p = 0; p < nProcs_; ++p)
    {
        ro[p] = int(pos)*b;
        rc[p] = nj_[p]*nm*b;
        pos += size_t(nj_[p])*nm;
    }

    allToAll_
    (
        reinterpret_cast<const char*>(sendBuf_.data()), sc, so,
        reinterpret_cast<char*>(recvBuf_.data()), rc, ro
    );

    // Unpack: from rank p, its planes x our modes, into pencil[m][j]
    pos = 0;
    for (int p = 0; p < nProcs_; ++p)
    {
        for (int jl = 0; jl < nj_[p]; ++jl)
        {
            const int j = jStart_[p] + jl;
            for (int m = 0; m < nm; ++m)
            {
                pencil_[size_t(m)*Ny_ + j] = recvBuf_[pos++];
            }
        }
    }
    (void)m0;
}


void fftPoisson::channelPoisson::fromPencils()
{
    const int M = Nx_*Nzc_;
    const int nl = nj_[rank_];
    const int nm = nModesLocal();

    if (nProcs_ == 1)
    {
        for (int j = 0; j < Ny_; ++j)
        {
            std::complex<double>* s = spec_ + size_t(j)*M;
            for (int m = 0; m < nm; ++m)
            {
                s[m] = pencil_[size_t(m)*Ny_ + j];
            }
        }
        return;
    }

    // The reverse of toPencils: recvBuf_ now sends, sendBuf_ receives
    std::vector<int> sc(nProcs_), so(nProcs_), rc(nProcs_), ro(nProcs_);
    const int b = int(sizeof(std::complex<double>));
    size_t pos = 0;
    for (int p = 0; p < nProcs_; ++p)
    {
        so[p] = int(pos)*b;
        for (int jl = 0; jl < nj_[p]; ++jl)
        {
            const int j = jStart_[p] + jl;
            for (int m = 0; m < nm; ++m)
            {
                recvBuf_[pos++] = pencil_[size_t(m)*Ny_ + j];
            }
        }
        sc[p] = nj_[p]*nm*b;
    }
    pos = 0;
    for (int q = 0; q < nProcs_; ++q)
    {
        const int nq = mStart_[q + 1] - mStart_[q];
        ro[q] = int(pos)*b;
        rc[q] = nl*nq*b;
        pos += size_t(nl)*nq;
    }

    allToAll_
    (
        reinterpret_cast<const char*>(recvBuf_.data()), sc, so,
        reinterpret_cast<char*>(sendBuf_.data()), rc, ro
    );

    pos = 0;
    for (int q = 0; q < nProcs_; ++q)
    {
        const int nq = mStart_[q + 1] - mStart_[q];
        for (int jl = 0; jl < nl; ++jl)
        {
            std::complex<double>* s = spec_ + size_t(jl)*M + mStart_[q];
            std::memcpy(s, &sendBuf_[pos], sizeof(std::complex<double>)*nq);
            pos += nq;
        }
    }
}


void fftPoisson::channelPoisson::solveTridiagonal()
{
    const int m0 = mStart_[rank_];
    const int nm = nModesLocal();
    const double a = ay_;
    // FFTW's forward + backward transform multiplies by Nx Nz
    const double scale = 1.0/(double(Nx_)*Nz_);

    for (int mm = 0; mm < nm; ++mm)
    {
        const int m = m0 + mm;
        const int kx = m / Nzc_;
        const int kz = m % Nzc_;
        const double lambda = lambdaX_[kx] + lambdaZ_[kz] + shift_;
        std::complex<double>* d = &pencil_[size_t(mm)*Ny_];

        // Rows of eq. (4): a u[j-1] + (lambda - 2a) u[j] + a u[j+1] = f[j],
        // the walls j = 0, Ny-1 with one neighbour (zero gradient: the
        // wall face carries no flux), diagonal lambda - a
        auto diag = [&](int j)
        {
            const int nNbr = (j > 0 ? 1 : 0) + (j < Ny_ - 1 ? 1 : 0);
            return lambda - nNbr*a;
        };

        const bool singular = (kx == 0 && kz == 0 && shift_ == 0);
        int jFirst = 0;

        if (singular)
        {
            // Eq. (5): the constant is in the null space.  Remove the mean
            // of f (the component no u can produce), pin u[0] = 0 and
            // drop row 0 (implied by the others once sum f = 0), then
            // return the zero-mean solution.
            std::complex<double> mean = 0;
            for (int j = 0; j < Ny_; ++j) mean += d[j];
            mean /= double(Ny_);
            for (int j = 0; j < Ny_; ++j) d[j] -= mean;

            d[0] = 0;
            if (Ny_ == 1) continue;
            jFirst = 1;
        }

        // Thomas algorithm on rows jFirst..Ny-1: forward elimination ...
        {
            double w = diag(jFirst);
            cPrime_[jFirst] = (jFirst < Ny_ - 1 ? a/w : 0);
            d[jFirst] /= w;
        }
        for (int j = jFirst + 1; j < Ny_; ++j)
        {
            const double w = diag(j) - a*cPrime_[j - 1];
            cPrime_[j] = (j < Ny_ - 1 ? a/w : 0);
            d[j] = (d[j] - a*d[j - 1])/w;
        }
        // ... and back substitution
        for (int j = Ny_ - 2; j >= jFirst; --j)
        {
            d[j] -= cPrime_[j]*d[j + 1];
        }

        if (singular)
        {
            std::complex<double> mean = 0;
            for (int j = 0; j < Ny_; ++j) mean += d[j];
            mean /= double(Ny_);
            for (int j = 0; j < Ny_; ++j) d[j] -= mean;
        }

        for (int j = 0; j < Ny_; ++j) d[j] *= scale;
    }
}


void fftPoisson::channelPoisson::solve(double* slab)
{
    const size_t n = size_t(slabSize());

    clockType::time_point t0 = clockType::now();
    if (n)
    {
        std::memcpy(real_, slab, sizeof(double)*n);
        fftw_execute(static_cast<fftw_plan>(forward_));
    }
    times_.fft += seconds(t0);

    t0 = clockType::now();
    toPencils();
    times_.transpose += seconds(t0);

    t0 = clockType::now();
    solveTridiagonal();
    times_.tridiagonal += seconds(t0);

    t0 = clockType::now();
    fromPencils();
    times_.transpose += seconds(t0);

    t0 = clockType::now();
    if (n)
    {
        fftw_execute(static_cast<fftw_plan>(backward_));
        std::memcpy(slab, real_, sizeof(double)*n);
    }
    times_.fft += seconds(t0);

    ++times_.solves;
}


void fftPoisson::channelPoisson::apply(const double* u, double* Au) const
{
    if (nProcs_ != 1)
    {
        throw std::logic_error("channelPoisson::apply: serial only");
    }
    auto at = [&](int i, int j, int k)
    {
        i = (i + Nx_) % Nx_;
        k = (k + Nz_) % Nz_;
        return u[(size_t(j)*Nx_ + i)*Nz_ + k];
    };
    for (int j = 0; j < Ny_; ++j)
    for (int i = 0; i < Nx_; ++i)
    for (int k = 0; k < Nz_; ++k)
    {
        const double c = at(i, j, k);
        double r =
            ax_*(at(i + 1, j, k) - 2*c + at(i - 1, j, k))
          + az_*(at(i, j, k + 1) - 2*c + at(i, j, k - 1))
          + shift_*c;
        if (j > 0) r += ay_*(at(i, j - 1, k) - c);
        if (j < Ny_ - 1) r += ay_*(at(i, j + 1, k) - c);
        Au[(size_t(j)*Nx_ + i)*Nz_ + k] = r;
    }
}

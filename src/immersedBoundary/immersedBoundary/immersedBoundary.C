/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"
#include "checkKeywords.H"
#include "fvmSup.H"

#include <ctime>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedBoundary::immersedBoundary
(
    const fvMesh& mesh,
    const dictionary& dict,
    const scalar nu
)
:
    mesh_(mesh),
    bucketOrigin_(Zero),
    bucketSize_(1),
    nBuckets_(1),
    bucketStart_(),
    bucketCells_(),
    maxCellReach_(0),
    localCellBox_(),
    candidateSlots_(),
    periodic_(mesh),
    levelSet_(),
    h_(Foam::cbrt(gMin(mesh.V().field()))),
    planes_(),
    boxCells_(),
    nGrid_(0),
    gridCell_(),
    pointPhi_(),
    pointStamp_(),
    stamp_(-1),
    particles_(),
    covers_(),
    imageCentres_(),
    solidCells_(),
    alphaSum_(mesh.nCells(), 0),
    alphaS_
    (
        IOobject
        (
            "alphaS",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero)
    ),
    Utarget_
    (
        IOobject
        (
            "Uparticle",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    ),
    beta_
    (
        IOobject
        (
            "betaIB",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(inv(dimTime), Zero)
    ),
    betaMax_(1e6),
    nu_(nu),
    penaltyNumber_(dict.getOrDefault<scalar>("interfacePenalty", 20)),
    coupling_
    (
        readChoice(dict, "coupling", {"automatic", "semiImplicit", "explicit"})
    ),
    couplingRelaxation_
    (
        readChoice(dict, "couplingRelaxation", {"exponential", "backwardEuler"})
    ),
    couplingIterations_(dict.getOrDefault<label>("couplingIterations", 1)),
    couplingTolerance_(dict.getOrDefault<scalar>("couplingTolerance", 0.01)),
    alphaForcing_(mesh.nCells(), 0),
    forcing_
    (
        IOobject
        (
            "fIB",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity/dimTime, Zero)
    ),
    couplingCoeffs_(),
    lineariseLoads_(false),
    geometryCpuTime_(0),
    innerMomentum0_(),
    innerAngularMomentum0_(),
    innerMomentum0Valid_(false)
{
    checkKeywords
    (
        dict,
        {
            "interfacePenalty", "coupling", "couplingRelaxation",
            "couplingIterations", "couplingTolerance", "cellSearch"
        }
    );
    if (couplingIterations_ < 1 || couplingIterations_ > 100)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'couplingIterations' in " << dict.name() << " = "
            << couplingIterations_ << " must be in [1, 100]"
            << exit(FatalIOError);
    }
    if (!(couplingTolerance_ > 0 && couplingTolerance_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'couplingTolerance' in " << dict.name() << " = "
            << couplingTolerance_ << " must be in (0, 1)"
            << exit(FatalIOError);
    }
    if (!(penaltyNumber_ > 0 && penaltyNumber_ < 1e6))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'interfacePenalty' in " << dict.name() << " = "
            << penaltyNumber_ << " must be positive (and < 1e6)"
            << exit(FatalIOError);
    }
    if (!(nu_ > 0))
    {
        FatalErrorInFunction
            << "Kinematic viscosity " << nu_ << " must be positive"
            << exit(FatalError);
    }

    const pointField& pts = mesh.points();
    const labelListList& cellPts = mesh.cellPoints();
    const vectorField& C = mesh.C();
    scalarField cellReach(mesh.nCells(), 0);
    forAll(cellReach, celli)
    {
        scalar r = 0;
        for (const label pointi : cellPts[celli])
        {
            r = max(r, mag(pts[pointi] - C[celli]));
        }
        cellReach[celli] = r;
    }

    const scalar hMax = Foam::cbrt(gMax(mesh.V().field()));
    if (hMax > 1.01*h_)
    {
        WarningInFunction
            << "Cell sizes vary from " << h_ << " to " << hMax
            << " m: the solid-fraction volume calibration assumes uniform"
            << " cubic cells (h = " << h_ << " m, the smallest) and is"
            << " approximate where the particles meet larger cells."
            << endl;
    }

    buildBuckets(cellReach);
    buildBoxCells();
    const word search(dict.getOrDefault<word>("cellSearch", "automatic"));
    if (search == "automatic")
    {
        buildGrid();
    }
    else if (search != "buckets")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'cellSearch' in " << dict.name() << " = " << search
            << "; allowed: (automatic buckets)"
            << exit(FatalIOError);
    }
    Info<< "immersedBoundary: cell search by rows of the box grid on "
        << returnReduce(label(gridCell_.size() > 0), sumOp<label>()) << " of "
        << Pstream::nProcs() << " ranks (by buckets of side 2h on the others)"
        << endl;

    Info<< "immersedBoundary: cell size h = " << h_ << " m, periodic axes "
        << periodic_.periodic() << ", bounds " << periodic_.bounds() << endl;
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    //- CPU time of the calling thread [s]: the per-rank cost of a stage,
    //  also where more ranks than cores share them (wall time would count
    //  the time a rank waits for a core)
    Foam::scalar threadCpuSeconds()
    {
        timespec ts;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return ts.tv_sec + 1e-9*ts.tv_nsec;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::word Foam::immersedBoundary::readChoice
(
    const dictionary& dict,
    const word& keyword,
    const wordList& choices
)
{
    const word choice(dict.getOrDefault<word>(keyword, choices[0]));
    if (!choices.found(choice))
    {
        string allowed;
        for (const word& w : choices)
        {
            allowed += (allowed.empty() ? "" : " ") + w;
        }
        FatalIOErrorInFunction(dict)
            << "Entry '" << keyword << "' in " << dict.name() << " = "
            << choice << "; allowed: (" << allowed.c_str() << ")"
            << exit(FatalIOError);
    }
    return choice;
}


Foam::scalar Foam::immersedBoundary::brinkmanRatio
(
    const scalar alphaS,
    const scalar A
) const
{
    if (alphaS >= 1 - SMALL)
    {
        return betaMax_;
    }
    return min(penaltyNumber_*alphaS/(1 - alphaS)*nu_/(h_*h_*A), betaMax_);
}


void Foam::immersedBoundary::calibrateLevelSets()
{
    // Every rank holds every particle, but covers only those near its
    // cells: calibrated on demand (levelSetRadius), a rank would calibrate
    // each radius on arrival, in whichever step a particle first comes
    // near it (1-2 ms a radius: with 5 % polydispersity every particle has
    // its own), and the radii near several ranks on each of them. Here
    // all radii are calibrated before the first cover, each on one rank,
    // and the results exchanged. The radii to calibrate are listed in
    // particle order, the first particle of each R/h (serially the radius
    // the on-demand calibration took). The particles are the same on every
    // rank and so are the caches (only this fills them: coverImage then
    // finds every radius), so the list is too, and an empty one needs no
    // communication: nothing is exchanged in a step without new radii.
    DynamicList<scalar> radii;
    labelHashSet keys;
    for (const ibParticle& particle : particles_)
    {
        const scalar R = particle.radius;
        if
        (
            !levelSet_.calibrated(R, h_)
         && keys.insert(levelSetSolidFraction::key(R, h_))
        )
        {
            radii.append(R);
        }
    }
    if (radii.empty())
    {
        return;
    }

    // Radius n on rank n mod nProcs
    const label nProcs = Pstream::nProcs();
    List<scalarList> ratios(nProcs);
    DynamicList<scalar> mine;
    for (label n = Pstream::myProcNo(); n < radii.size(); n += nProcs)
    {
        mine.append(levelSetSolidFraction::calibrate(radii[n], h_));
    }
    ratios[Pstream::myProcNo()] = mine;
    Pstream::gatherList(ratios);
    Pstream::scatterList(ratios);
    label received = 0;
    for (const scalarList& r : ratios)
    {
        received += r.size();
    }
    if (received != radii.size())
    {
        FatalErrorInFunction
            << "The ranks calibrated " << received << " level-set radii for "
            << radii.size() << " radii missing on this rank: their particle"
            << " sets differ" << abort(FatalError);
    }
    forAll(radii, n)
    {
        levelSet_.setCalibration(radii[n], h_, ratios[n % nProcs][n/nProcs]);
    }
}


void Foam::immersedBoundary::coverImage
(
    const label p,
    const point& imageCentre
)
{
    const ibParticle& particle = particles_[p];
    const scalar Rls = levelSet_.levelSetRadius(particle.radius, h_);

    const label image = imageCentres_[p].size();
    imageCentres_[p].append(imageCentre);
    if (gridCell_.size())
    {
        coverImageOnGrid(p, image, imageCentre, Rls);
        return;
    }

    DynamicList<label>& slots = candidateSlots_;
    slotsNear(imageCentre, Rls, slots);
    if (stamp_ == labelMax)
    {
        pointStamp_ = -1;                   // (after 2^31 images)
        stamp_ = -1;
    }
    ++stamp_;                               // new corner distances

    const pointField& pts = mesh_.points();
    const labelListList& cellPts = mesh_.cellPoints();
    // beyond this no cell reaches the level set (skips the square root)
    const scalar far2 = sqr(Rls + maxCellReach_);

    for (const label n : slots)
    {
        const scalar d2 = magSqr(bucketCentres_[n] - imageCentre);
        if (d2 >= far2)
        {
            continue;
        }
        const scalar d = Foam::sqrt(d2);
        scalar alpha;
        const label celli = bucketCells_[n];
        if (d - bucketReach_[n] >= Rls)
        {
            continue;                       // wholly outside
        }
        else if (d + bucketReach_[n] <= Rls)
        {
            alpha = 1;                      // wholly inside
        }
        else if (boxCells_[n].order >= 0)
        {
            // the corners from the cell's two planes per axis: the squared
            // coordinate differences, summed x + y + z as magSqr does
            const boxCell& bc = boxCells_[n];
            scalar dx2[2], dy2[2], dz2[2];
            for (label s = 0; s < 2; ++s)
            {
                const scalar dx = planes_[0][bc.i + s] - imageCentre.x();
                const scalar dy = planes_[1][bc.j + s] - imageCentre.y();
                const scalar dz = planes_[2][bc.k + s] - imageCentre.z();
                dx2[s] = dx*dx;
                dy2[s] = dy*dy;
                dz2[s] = dz*dz;
            }
            alpha = levelSetSolidFraction::cornerFraction
            (
                8,
                [&](const label k)
                {
                    const label code = bc.order >> (3*k);
                    return Foam::sqrt
                    (
                        dx2[code & 1] + dy2[(code >> 1) & 1]
                      + dz2[(code >> 2) & 1]
                    ) - Rls;
                }
            );
        }
        else
        {
            // the corners' signed distances, each computed once per image
            // (a point is shared by up to 8 cut cells)
            const labelList& corners = cellPts[celli];
            alpha = levelSetSolidFraction::cornerFraction
            (
                corners.size(),
                [&](const label k)
                {
                    const label pointi = corners[k];
                    if (pointStamp_[pointi] != stamp_)
                    {
                        pointStamp_[pointi] = stamp_;
                        pointPhi_[pointi] = mag(pts[pointi] - imageCentre) - Rls;
                    }
                    return pointPhi_[pointi];
                }
            );
        }
        if (alpha <= 0)
        {
            continue;
        }
        covers_[p].append(cover{celli, image, alpha});
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::update(const UList<ibParticle>& particles)
{
    // Reset the previous step's cells only
    for (const label celli : solidCells_)
    {
        alphaSum_[celli] = 0;
        alphaS_[celli] = 0;
        alphaForcing_[celli] = 0;
        Utarget_[celli] = Zero;
        beta_[celli] = 0;
        forcing_[celli] = Zero;
    }
    solidCells_.clear();

    if (particles.size() != innerMomentum0_.size())
    {
        // A changed particle set invalidates the inner-momentum history
        // (a history restored for the same particles is kept)
        innerMomentum0Valid_ = false;
    }
    particles_ = particles;
    covers_.setSize(particles_.size());
    imageCentres_.setSize(particles_.size());

    const scalar cpuStart = threadCpuSeconds();
    calibrateLevelSets();

    // Rank-local: every rank holds all particles (the DEM state is
    // replicated), but only the images that can reach one of its own cells
    // are looked at further. The level-set radius exceeds R by a fraction
    // of h (levelSetSolidFraction), so R + 2h plus the largest cell reach
    // bounds the sphere's influence; the others cost a box test, not a
    // level-set calibration and a bucket query each.
    const vectorField& C = mesh_.C();
    vectorField& Ut = Utarget_.primitiveFieldRef();  // zero: reset above
    DynamicList<point> images;
    forAll(particles_, p)
    {
        covers_[p].clear();
        imageCentres_[p].clear();
        const scalar R = particles_[p].radius;
        periodic_.images(particles_[p].centre, R, 2*h_, images);
        const vector reach(vector::uniform(R + 2*h_ + maxCellReach_));
        for (const point& c : images)
        {
            if (localCellBox_.overlaps(boundBox(c - reach, c + reach)))
            {
                coverImage(p, c);
            }
        }
        // The sums of the fractions and of setTargetField's fraction-weighted
        // velocities, while this particle's covers are in cache (one pass
        // over them instead of two later; the same terms in the same order,
        // so the same bits as setTargetField)
        const ibParticle& particle = particles_[p];
        const List<point>& centres = imageCentres_[p];
        forEachCover
        (
            covers_[p],
            [&](const cover& cv)
            {
                alphaSum_[cv.cell] += cv.alpha;
                Ut[cv.cell] += coverTarget(particle, centres, C, cv);
            },
            alphaSum_, C, Ut
        );
    }
    // The solid cells in ascending order, from one pass over the local
    // cells (every cover has alpha > 0): each loop over them in the step
    // (blend, penalty, forcing, flux) then streams through the fields
    // instead of jumping between the particles' regions
    forAll(alphaSum_, celli)
    {
        if (alphaSum_[celli] > 0)
        {
            solidCells_.append(celli);
        }
    }
    for (const label celli : solidCells_)
    {
        alphaS_[celli] = min(alphaSum_[celli], scalar(1));
        Ut[celli] /= alphaSum_[celli];
    }
    geometryCpuTime_ += threadCpuSeconds() - cpuStart;

    // Forcing weight for the start-of-step blend, from the diagonal of the
    // momentum matrix estimated as 1/dt + 6 nu/h^2 (Euler, uniform cells);
    // addPenalty() recomputes it from the assembled matrix
    const scalar Aestimate = 1/mesh_.time().deltaTValue() + 6*nu_/(h_*h_);
    for (const label celli : solidCells_)
    {
        const scalar r = brinkmanRatio(alphaS_[celli], Aestimate);
        alphaForcing_[celli] = r/(1 + r);
    }
    alphaS_.correctBoundaryConditions();
}


void Foam::immersedBoundary::setTargetField()
{
    // Target velocity: the fraction-weighted mean over the covering particles
    const vectorField& C = mesh_.C();
    for (const label celli : solidCells_)
    {
        Utarget_[celli] = Zero;
    }
    forAll(particles_, p)
    {
        const ibParticle& particle = particles_[p];
        const List<point>& images = imageCentres_[p];
        vectorField& Ut = Utarget_.primitiveFieldRef();
        forEachCover
        (
            covers_[p],
            [&](const cover& cv)
            {
                Ut[cv.cell] += coverTarget(particle, images, C, cv);
            },
            C, Ut
        );
    }
    for (const label celli : solidCells_)
    {
        Utarget_[celli] /= alphaSum_[celli];
    }
}


void Foam::immersedBoundary::setTargetVelocity
(
    const UList<ibParticle>& particles
)
{
    if (particles.size() != particles_.size())
    {
        FatalErrorInFunction
            << "Target velocities for " << particles.size()
            << " particles; the step's geometry has " << particles_.size()
            << abort(FatalError);
    }
    forAll(particles_, p)
    {
        particles_[p].U = particles[p].U;
        particles_[p].omega = particles[p].omega;
    }
    setTargetField();
}


void Foam::immersedBoundary::innerMomenta
(
    const volVectorField& U,
    List<vector>& M,
    List<vector>& L
) const
{
    const label n = particles_.size();
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    vectorField sums(2*n, Zero);
    const vectorField& Ui = U.primitiveField();
    forAll(particles_, p)
    {
        forEachCover
        (
            covers_[p],
            [&](const cover& cv)
            {
                const vector& u = Ui[cv.cell];
                sums[2*p] += cv.alpha*V[cv.cell]*u;
                sums[2*p + 1] +=
                    cv.alpha*V[cv.cell]
                   *((C[cv.cell] - imageCentres_[p][cv.image]) ^ u);
            },
            C, V, Ui
        );
    }
    reduce(sums, sumOp<vectorField>());
    M.setSize(n);
    L.setSize(n);
    forAll(M, p)
    {
        M[p] = sums[2*p];
        L[p] = sums[2*p + 1];
    }
}


void Foam::immersedBoundary::couplingCoefficients
(
    const fvVectorMatrix& UEqn,
    const volScalarField& AU
)
{
    // Linearisation of the load in the particle's own velocity, the fluid
    // outside the forced cells held (Tschisgale, Kempe & Froehlich 2017,
    // J. Comput. Phys. 339, sec. 3: the forced layer's fluid mass joins the
    // particle's in its velocity update). A change dU of particle p moves
    // the target of cell i by w_i dU (w_i its share of the cell), the
    // blended velocity by alpha_f,i w_i dU, and so
    //   forcing   df_i = alpha_f,i (A_i w_i dU + sum_n a_in alpha_f,n w_n dU / V_i)
    //   load      dF = -sum_i w_i V_i df_i + (1/dt) sum_i alpha_pi V_i alpha_f,i w_i dU
    // (the second term from the inner-momentum rate), i.e. dF = -K_t dU with
    //   K_t = sum_i w_i alpha_f,i (V_i A_i w_i + sum_n a_in alpha_f,n w_n)
    //       - (1/dt) sum_i alpha_pi alpha_f,i w_i V_i        (per unit density);
    // likewise dT = -K_r dW with r x (dW x s) = ((r.s) I - s r^T) dW, K_r the
    // largest eigenvalue of that (symmetrised) tensor. Inside the particle
    // the two terms cancel (a rigid interior has no viscous stress), so K
    // is carried by the interface cells: about the viscous resistance of the
    // forced layer against the fluid next to it, plus the forced fluid mass
    // outside the sphere over dt.
    // a_in: the off-diagonal coefficients of the (unpenalised) matrix;
    // neighbours across coupled patches are held (a slightly larger K).
    const label n = particles_.size();
    couplingCoeffs_.setSize(n);
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    const scalarField& A = AU.primitiveField();
    const scalarField& upper = UEqn.upper();
    const scalarField& lower = UEqn.lower();
    const labelUList& own = mesh_.owner();
    const labelUList& nbr = mesh_.neighbour();
    const cellList& cells = mesh_.cells();
    const label nInternal = mesh_.nInternalFaces();
    const scalar rDeltaT = 1/mesh_.time().deltaTValue();
    const scalar lambda = viscousScreeningNumber();

    // Particle p's cover entry per cell (-1: not covered by p); every entry
    // set below is reset before the next particle
    if (coverOf_.size() != mesh_.nCells())
    {
        coverOf_.setSize(mesh_.nCells());
        coverOf_ = -1;
    }
    labelList& coverOf = coverOf_;

    forAll(particles_, p)
    {
        const List<cover>& cvs = covers_[p];
        forAll(cvs, k)
        {
            coverOf[cvs[k].cell] = k;
        }
        scalar Kt = 0;
        tensor Kr(Zero);
        for (const cover& cv : cvs)
        {
            const label i = cv.cell;
            const scalar wi = cv.alpha/alphaSum_[i];
            const scalar afi = alphaForcing_[i];
            if (afi <= 0)
            {
                continue;
            }
            const vector ri = C[i] - imageCentres_[p][cv.image];
            const scalar diag = V[i]*A[i]*wi - rDeltaT*cv.alpha*V[i];
            // The neighbours' sum of c_n ((r_i.r_n) I - r_n r_i^T) is
            // (r_i.S) I - S r_i^T with S = sum c_n r_n: accumulated as the
            // vector S (r_i is the same for all of them)
            scalar kt = diag;
            vector S = diag*ri;
            for (const label facei : cells[i])
            {
                if (facei >= nInternal)
                {
                    continue;
                }
                const bool isOwner = own[facei] == i;
                const label nb = isOwner ? nbr[facei] : own[facei];
                const label kn = coverOf[nb];
                if (kn < 0)
                {
                    continue;
                }
                const scalar a = isOwner ? upper[facei] : lower[facei];
                const scalar wn = cvs[kn].alpha/alphaSum_[nb];
                const scalar c = a*alphaForcing_[nb]*wn;
                const vector rn = C[nb] - imageCentres_[p][cvs[kn].image];
                kt += c;
                S += c*rn;
            }
            Kt += wi*afi*kt;
            Kr += wi*afi*((ri & S)*I - (S*ri));
        }
        for (const cover& cv : cvs)
        {
            coverOf[cv.cell] = -1;
        }
        // The frozen layer holds the fluid next to it, so it overestimates
        // the resistance where the step's viscous reach sqrt(nu dt) spans
        // several cells (K dt ~ 50 m_p at nu dt/h^2 ~ 20); the isolated
        // sphere's one-step resistance bounds it there. Both are only the
        // starting slope of the coupling iterations, which take the secant
        // of the loads between passes (semiImplicitCoupling).
        const vector ev(eigenValues(symm(Kr)));
        const vector Ksphere(sphereResistance(particles_[p].radius, lambda));
        couplingCoeffs_[p] = vector
        (
            min(max(Kt, scalar(0)), Ksphere.x()),
            min(max(cmptMax(ev), scalar(0)), Ksphere.y()),
            0
        );
    }
}


Foam::scalar Foam::immersedBoundary::viscousScreeningNumber() const
{
    // lambda = sqrt(c/(nu dt)), c the ddt scheme's coefficient of u^{n+1}
    // (Euler 1, backward 3/2; other schemes: c = 1, only a starting slope,
    // see couplingCoefficients); once per step, not per particle
    const ITstream& ddt = mesh_.ddtScheme("ddt(U)");
    const bool backward =
        ddt.size() && ddt[0].isWord() && ddt[0].wordToken() == "backward";
    scalar c = 1;
    if (backward && mesh_.time().timeIndex() > 1)
    {
        c = 1.5;
    }
    return Foam::sqrt(c/(nu_*mesh_.time().deltaTValue()));
}


Foam::vector Foam::immersedBoundary::sphereResistance
(
    const scalar R,
    const scalar lambda
) const
{
    // One implicit step of the unsteady Stokes equations, (c/dt) u - nu
    // lap u + grad p = 0 with u = U (+ w x r) on the sphere, is the
    // oscillating-sphere problem at lambda^2 = c/(nu dt), c the ddt
    // scheme's coefficient of u^{n+1} (Euler 1, backward 3/2):
    //   K_t = 6 pi mu R (1 + lambda R + lambda^2 R^2/9)
    //   K_r = 8 pi mu R^3 (1 + lambda R + lambda^2 R^2/3)/(1 + lambda R)
    // (Landau & Lifshitz, Fluid Mechanics, sec. 24, problems 5 and 2; the
    // lambda^2 term of K_t is the added mass m_f/(2 dt)); per unit density
    // here. Periodic images and neighbours raise the true value: the
    // coupling iterations correct it.
    const scalar lambdaR = lambda*R;
    const scalar Kt =
        6*constant::mathematical::pi*nu_*R
       *(1 + lambdaR + sqr(lambdaR)/9);
    const scalar Kr =
        8*constant::mathematical::pi*nu_*pow3(R)
       *(1 + lambdaR + sqr(lambdaR)/3)/(1 + lambdaR);
    return vector(Kt, Kr, 0);
}


Foam::List<Foam::scalar> Foam::immersedBoundary::particleVolumes() const
{
    List<scalar> vol(particles_.size(), Zero);
    const scalarField& V = mesh_.V();
    forAll(particles_, p)
    {
        for (const cover& cv : covers_[p])
        {
            vol[p] += cv.alpha*V[cv.cell];
        }
    }
    Pstream::listCombineGather(vol, plusEqOp<scalar>());
    Pstream::listCombineScatter(vol);
    return vol;
}


void Foam::immersedBoundary::innerMomentum
(
    List<vector>& momentum,
    List<vector>& angularMomentum,
    bool& valid
) const
{
    momentum = innerMomentum0_;
    angularMomentum = innerAngularMomentum0_;
    valid = innerMomentum0Valid_;
}


void Foam::immersedBoundary::setInnerMomentum
(
    const List<vector>& momentum,
    const List<vector>& angularMomentum,
    const bool valid
)
{
    innerMomentum0_ = momentum;
    innerAngularMomentum0_ = angularMomentum;
    innerMomentum0Valid_ = valid;
}


// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Class
    Foam::immersedBoundary

Description
    Fictitious-domain immersed boundary on the finite-volume mesh.

    Each fluid step:
      1. update(particles): solid fraction alpha_s per cell from the sphere
         geometry (levelSetSolidFraction), found only among the cells near
         each particle (per particle and periodic image, row by row on a
         grid of box cells, else a bucket-grid query: cost scales with the
         number of particles and their size, not with the mesh size), and
         the rigid-body target velocity
         u_t = U_p + omega_p x (x - x_p) in those cells.
      2. In each PIMPLE outer iteration:
         - the momentum predictor is solved with the forcing as an
           implicit penalty towards u_t (addPenalty: beta (u_t - U)), a
           Brinkman term (cf. Angot, Bruneau & Fabrie 1999) of strength
              beta = C alpha_s/(1 - alpha_s) nu/h^2   (interface cells),
              beta = 1e6 A                           (alpha_s = 1),
           which returns the blend U = (1 - alpha_f) U_fluid + alpha_f u_t
           with alpha_f = beta/(A + beta); in units of nu/h^2, so the
           hydrodynamic radius does not depend on the time step; C = 20
           from Zick & Homsy's drag at d/h = 10 (why and how:
           doc/immersedBoundary.md);
         - computeForcing(UEqn, A, H, gradp) then sets the explicit forcing
           density that makes the (unpenalised) discrete momentum equation
           A U = H - grad(p) + f return u_t in solid cells,
              f = alpha_f (A u_t - H + grad(p))
           (the fictitious-domain direct forcing of Uhlmann 2005 eq. 13 and
           Kempe & Froehlich 2012 eq. 9, written for the implicit FV
           matrix), and addForcingFlux adds rAU f to HbyA before its flux is
           taken: the forcing flux is part of the pressure equation, so the
           corrected velocity stays divergence-free, and the fluid receives
           exactly rho f, which keeps the momentum of fluid + particles
           conserved. Further outer correctors are extra direct-forcing
           iterations.
      3. hydrodynamicLoads(U, rho): per-particle force and torque
            F_p = -rho_f sum_i w_pi f_i V_i + rho_f d/dt sum_i alpha_pi u_i V_i
            T_p = -rho_f sum_i w_pi r_i x f_i V_i
                  + rho_f d/dt sum_i alpha_pi r_i x u_i V_i
         (Kempe & Froehlich 2012, eqs. 11-12: the rate of change of the
         fluid momentum inside the particle keeps neutrally buoyant
         particles stable), r_i = x_i - x_image, w_pi = alpha_pi/alpha_i the
         particle's share of a cell. All per-particle sums of one step go
         through ONE parallel reduction.

    Parallel: every rank holds all particles (the DEM state is replicated)
    and forces only its own cells; periodic images are formed from the
    global mesh bounds, so a particle crossing a cyclic patch and/or a
    processor boundary is forced on every side.

SourceFiles
    immersedBoundary.C
    immersedBoundaryForcing.C
    immersedBoundaryLoads.C
    immersedBoundaryBuckets.C
    immersedBoundaryBoxCells.C
    immersedBoundaryGrid.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBoundary_H
#define immersedBoundary_H

#include "fvMesh.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "ibParticle.H"
#include "levelSetSolidFraction.H"
#include "periodicImages.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class immersedBoundary
{
public:

    //- Hydrodynamic load on one particle
    struct load
    {
        vector force = Zero;
        vector torque = Zero;

        //- Estimated one-step resistance [kg/s], [kg m^2/s]: the load's
        //  decrease per unit increase of the particle's target velocity
        //  (angular velocity) over the step,
        //      F(U) = force - dragCoeff (U - U_t),
        //      T(w) = torque - spinDragCoeff (w - w_t)
        //  (U_t, w_t the target the fluid was forced with; see
        //  couplingCoefficients): the starting slope of the semi-implicit
        //  coupling iterations (semiImplicitCoupling)
        scalar dragCoeff = 0;
        scalar spinDragCoeff = 0;
    };

private:

    //- One cell covered (partly) by one particle image: the image is an
    //  index into imageCentres_[p] (16 bytes, not 40 with the centre in
    //  it: every per-particle loop streams through the covers)
    struct cover
    {
        label cell;
        label image;
        scalar alpha;
    };

    //- An axis-aligned box cell: its lower corner on planes (i, j, k) of
    //  planes_, the upper one on (i + 1, j + 1, k + 1); bits 3n..3n+2 of
    //  order say which of the two coordinates (x, y, z) the n-th point of
    //  cellPoints has. order -1: not a box cell (corners from the points).
    struct boxCell
    {
        label i, j, k;
        label order;
    };

    // Private data

        const fvMesh& mesh_;

        // Cell search, where the local cells are not a grid of box cells
        // (gridCell_ below; the shear-cell meshes are): the local cells
        // binned by centre into a uniform
        // grid of buckets (side 2h), CSR storage. A particle's candidate
        // cells are the cells of the buckets its box overlaps (grown by the
        // largest cell reach): no per-query geometry, cost proportional to
        // the cells near the particle. What coverImage reads of a
        // candidate is stored in the buckets' order (slot n of
        // bucketCells_), so that it streams through memory instead of
        // reading the mesh's cell arrays at scattered labels.

            point bucketOrigin_;
            scalar bucketSize_;
            FixedList<label, 3> nBuckets_;
            labelList bucketStart_;
            labelList bucketCells_;
            scalar maxCellReach_;

            //- Per slot: the cell's centre and its largest centre-corner
            //  distance (reach)
            pointField bucketCentres_;
            scalarField bucketReach_;

            //- Bounding box of this rank's cells (their centres grown by
            //  the largest cell reach)
            boundBox localCellBox_;

            //- Scratch of coverImage: the candidate slots of one image
            //  (kept, so that its storage is not reallocated per image)
            DynamicList<label> candidateSlots_;

        periodicImages periodic_;

        levelSetSolidFraction levelSet_;

        //- Cell size h = cbrt(min V) (uniform cubic cells assumed for the
        //  level-set calibration; see levelSetSolidFraction). The minimum,
        //  not the mean: a mean rounds differently on different rank
        //  counts, and h sets DEM parameters (the lubrication cut-off) that
        //  a restart compares bit for bit.
        scalar h_;

        //- The mesh's point coordinates per axis, sorted and merged where
        //  they differ by less than 1e-9 h (the planes), and per bucket
        //  slot the cell as a box on them (buildBoxCells,
        //  immersedBoundaryBoxCells.C)
        FixedList<scalarList, 3> planes_;
        List<boxCell> boxCells_;

        //- Where every local cell is a box cell, one to a box: the cell
        //  of each box (i, j, k) of the planes, -1 where no local cell; the
        //  cell search then goes row by row (coverImageOnGrid,
        //  immersedBoundaryGrid.C). Empty: the buckets.
        FixedList<label, 3> nGrid_;
        labelList gridCell_;

        //- Scratch of coverImage for cells that are not boxes: signed
        //  distance of a mesh point to the level set of the current image,
        //  valid where pointStamp_ equals stamp_ (one count per image, so
        //  nothing is reset); sized only where such cells exist
        scalarField pointPhi_;
        labelList pointStamp_;
        label stamp_;

        //- Particles of the current step
        List<ibParticle> particles_;

        //- Cells covered by each particle (local cells only)
        List<DynamicList<cover>> covers_;

        //- Centres of the periodic images of each particle that cover
        //  local cells (cover::image indexes them)
        List<DynamicList<point>> imageCentres_;

        //- Cells with a non-zero solid fraction
        DynamicList<label> solidCells_;

        //- Unclipped sum of the particles' fractions per cell
        scalarField alphaSum_;

        //- Solid fraction (sum over particles, clipped to 1)
        volScalarField alphaS_;

        //- Rigid-body target velocity, alpha-weighted over particles
        volVectorField Utarget_;

        //- Penalty coefficient of the predictor [1/s] (zero outside)
        volScalarField beta_;

        //- Largest alpha/(1 - alpha) used in beta (cells with alpha -> 1)
        scalar betaMax_;

        //- Kinematic viscosity of the fluid [m^2/s]
        scalar nu_;

        //- Interface penalty number C: in a partly solid cell the forcing
        //  acts, at steady state, as a Brinkman drag
        //      beta (u_t - u),  beta = C alpha_s/(1 - alpha_s) nu/h^2,
        //  whatever the time step: the forcing weight is
        //      alpha_f = r/(1 + r),  r = beta/A = C alpha_s/(1 - alpha_s) nu/(h^2 A)
        //  (A the diagonal of the momentum matrix, 1/dt + 6 nu/h^2 on
        //  uniform cells with Euler). The plain blend alpha_f = alpha_s is
        //  r = alpha_s/(1 - alpha_s): its Brinkman drag grows as 1/dt, so the
        //  hydrodynamic radius of a sphere shrank or grew with the time step
        //  (doc/immersedBoundary.md).
        scalar penaltyNumber_;

        //- Fluid-particle coupling: 'semiImplicit' (the loads carry their
        //  linearisation in the particle velocity, load::dragCoeff, which
        //  the DEM treats implicitly), 'explicit' (coefficients zero) or
        //  'automatic' (the default: the suspension uses the coefficients
        //  only where the step exceeds half the particles' rotational
        //  response time, particleSuspension::advance)
        word coupling_;

        //- Semi-implicit coupling: how the load held over the step relaxes
        //  the particle (semiImplicitCoupling): 'exponential' (the default:
        //  the DEM sub-steps' drag, the fluid forced with the step-mean
        //  velocity) or 'backwardEuler' (the drag scaled so that the step
        //  relaxes as one backward-Euler step, the fluid forced with the
        //  end-of-step velocity: the monolithic implicit step of fluid and
        //  particle)
        word couplingRelaxation_;

        //- Semi-implicit coupling: largest number of fluid passes per step
        //  (coupling iterations) and the tolerance on the momentum the
        //  fluid and the particle disagree on, relative to the largest
        //  particle momentum (semiImplicitCoupling)
        label couplingIterations_;
        scalar couplingTolerance_;

        //- The entry 'keyword' of the options, one of 'choices' (default:
        //  the first), or a FatalIOError naming the allowed ones
        static word readChoice
        (
            const dictionary& dict,
            const word& keyword,
            const wordList& choices
        );

        //- Brinkman ratio beta/A of a partly solid cell for the matrix
        //  diagonal A
        scalar brinkmanRatio(const scalar alphaS, const scalar A) const;

        //- Forcing weight alpha_f per cell
        scalarField alphaForcing_;

        //- Forcing density of the last corrector [m/s^2]
        volVectorField forcing_;

        //- Local (this rank's) sums of the semi-implicit coupling
        //  coefficients per particle, (K_t, K_r, 0) / rho_f, set by
        //  computeForcing where lineariseLoads_, reduced with the loads
        List<vector> couplingCoeffs_;

        //- Scratch of couplingCoefficients: per cell the cover entry of the
        //  particle in hand, -1 elsewhere (kept between calls, all -1
        //  there: a whole-mesh list per call cost O(cells) per step)
        labelList coverOf_;

        //- Whether this step's loads carry their linearisation (a
        //  semi-implicit step): the coefficients cost a pass over the
        //  covered cells' faces per corrector, which an explicit step does
        //  not use
        bool lineariseLoads_;

        //- Thread CPU time [s] spent in update()'s particle loop on this
        //  rank (cover search, solid fractions, target field), summed over
        //  the run: the part of the step that rank-local particle geometry
        //  makes scale with the ranks (benchmarks/geometryScaling)
        scalar geometryCpuTime_;

        //- Fluid momentum (per unit density) inside each particle, and its
        //  moment, at the previous step; valid_ false until first loads
        List<vector> innerMomentum0_;
        List<vector> innerAngularMomentum0_;
        bool innerMomentum0Valid_;

        //- Inner momenta of the last hydrodynamicLoads() call, made the
        //  history by acceptLoads() (a rejected coupling pass leaves the
        //  history as it was)
        List<vector> innerMomentumNew_;
        List<vector> innerAngularMomentumNew_;


    // Private member functions

        //- Bin the local cells into buckets (cellReach: the largest
        //  distance from each cell centre to its corners)
        void buildBuckets(const scalarField& cellReach);

        //- The bucket (i, j, k), x fastest as blockMesh numbers the cells:
        //  a particle's candidates then come in nearly ascending cell
        //  order, and every later loop over its covers reads the cell
        //  fields in that order
        label bucketIndex(const label i, const label j, const label k) const
        {
            return (k*nBuckets_[1] + j)*nBuckets_[0] + i;
        }

        //- How many covers ahead the per-cover loops prefetch the cell
        //  fields: a particle's covers go through its cells row by row,
        //  every row a cache miss in every field read, and such a loop
        //  otherwise waits on memory (about 50 ns a cover, measured in
        //  hydrodynamicLoads on the d/h = 8 shear cell)
        static constexpr label prefetchDistance = 16;

        //- body(cv) for each cover cv of cvs in order, with fields[cell]
        //  of the cover prefetchDistance ahead loaded into the cache
        template<class Body, class... Fields>
        static void forEachCover
        (
            const UList<cover>& cvs,
            const Body& body,
            const Fields&... fields
        )
        {
            const label n = cvs.size();
            for (label k = 0; k < n; ++k)
            {
                if (k + prefetchDistance < n)
                {
                    const label ahead = cvs[k + prefetchDistance].cell;
                    (__builtin_prefetch(fields.cdata() + ahead), ...);
                }
                body(cvs[k]);
            }
        }

        //- Squared distance from x to the slab [lo, hi] (0 inside): the
        //  pruning of both cell searches
        static scalar slabGap2(const scalar x, const scalar lo, const scalar hi)
        {
            const scalar g = x < lo ? lo - x : (x > hi ? x - hi : 0);
            return g*g;
        }

        //- Bucket slots (into bucketCells_) of the local cells that may
        //  touch the sphere (centre, radius): a superset of those whose
        //  centre lies within radius + the largest cell reach of its centre
        void slotsNear
        (
            const point& centre,
            const scalar radius,
            DynamicList<label>& slots
        ) const;

        //- Find the axis-aligned box cells (immersedBoundaryBoxCells.C)
        void buildBoxCells();

        //- The box (i, j, k) of the planes, x fastest
        label gridIndex(const label i, const label j, const label k) const
        {
            return (k*nGrid_[1] + j)*nGrid_[0] + i;
        }

        //- Set gridCell_ where the local cells are a grid of box cells
        //  (after buildBoxCells; immersedBoundaryGrid.C)
        void buildGrid();

        //- coverImage on the grid of box cells, for image number image of
        //  particle p and the level-set radius Rls
        void coverImageOnGrid
        (
            const label p,
            const label image,
            const point& imageCentre,
            const scalar Rls
        );

        //- Cells of one image of one particle, appended to covers_[p]
        void coverImage(const label p, const point& imageCentre);

        //- Calibrate the level-set radius of every particle radius not yet
        //  cached, the radii shared out between the ranks (collective)
        void calibrateLevelSets();

        //- Semi-implicit coupling coefficients of each particle (per unit
        //  density, this rank's cells) for the momentum matrix UEqn and
        //  its diagonal A = UEqn.A()
        void couplingCoefficients
        (
            const fvVectorMatrix& UEqn,
            const volScalarField& A
        );

        //- lambda = sqrt(c/(nu dt)) of one implicit step of ddt(U)
        scalar viscousScreeningNumber() const;

        //- One-step resistance of an isolated sphere of radius R per unit
        //  density, (K_t, K_r, 0)/rho_f, for lambda of viscousScreeningNumber
        vector sphereResistance(const scalar R, const scalar lambda) const;

        //- Rigid-body target velocity of the covered cells from particles_
        void setTargetField();

        //- A cover's term of the target's sum: its fraction times the
        //  particle's rigid-body velocity at the cell centre C
        vector coverTarget
        (
            const ibParticle& particle,
            const List<point>& imageCentres,
            const vectorField& C,
            const cover& cv
        ) const
        {
            return
                cv.alpha
               *particle.rigidVelocity(C[cv.cell], imageCentres[cv.image]);
        }

        //- Fluid momentum and its moment inside each particle (per unit
        //  density), summed over all ranks: sum alpha u V, sum alpha r x u V
        void innerMomenta
        (
            const volVectorField& U,
            List<vector>& M,
            List<vector>& L
        ) const;

public:

    // Constructors

        //- Construct for a mesh (collective), with the options
        //      interfacePenalty  C;   // default: see penaltyNumber_
        //      coupling  automatic;   // | semiImplicit | explicit
        //      cellSearch automatic;  // rows of the box grid where the
        //                             // local cells are one; | buckets
        //  and the fluid's kinematic viscosity nu
        immersedBoundary
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const scalar nu
        );


    // Member functions

        //- Particles and their geometry for this step
        void update(const UList<ibParticle>& particles);

        //- New target velocities (U, omega) of the same particles at the
        //  same positions (a semi-implicit coupling pass): the geometry of
        //  update() is kept
        void setTargetVelocity(const UList<ibParticle>& particles);

        //- Blend the velocity of the covered cells towards the target,
        //  U += alpha_f (u_t - U), at the start of a step. The old-time
        //  field is kept, so ddt(U) still sees u^n; what changes is the
        //  neighbour velocity inside H(U): without it the forcing would also
        //  fight the viscous coupling to stale neighbour values inside the
        //  particle, an error of order nu dt/h^2 that acts like extra added
        //  mass and makes neutrally buoyant particles unstable.
        //  Also starts the inner-momentum history from the current field.
        void imposeTargetVelocity(volVectorField& U);

        //- Add the implicit penalty beta (u_t - U) to a momentum matrix;
        //  A: the diagonal UEqn.A() of the matrix without the penalty
        void addPenalty(fvVectorMatrix& UEqn, const volScalarField& A);

        //- The momentum predictor: solve UEqn + penalty == -gradp for U and
        //  leave UEqn as it was (the forcing and the pressure corrector need
        //  the unpenalised matrix). The penalty and the pressure gradient go
        //  into UEqn itself and its diagonal and source are then restored
        //  from copies, bit for bit: solving a copy of the matrix cost two
        //  copies of every coefficient per predictor (the copy and the tmp
        //  of '=='), 1.4 % of a 2-rank step of benchmarks/ibmOverhead
        void solvePenalisedPredictor
        (
            fvVectorMatrix& UEqn,
            const volScalarField& A,
            const volVectorField& gradp
        );

        //- Explicit forcing density for the momentum equation UEqn, its
        //  A = UEqn.A() and H = UEqn.H() at the predicted velocity, and the
        //  pressure gradient it is solved with (A and H passed in: the
        //  first pressure corrector needs the same two fields)
        void computeForcing
        (
            const fvVectorMatrix& UEqn,
            const volScalarField& A,
            const volVectorField& H,
            const volVectorField& gradp
        );

        //- Add the forcing's contribution rAU f to HbyA (pressure corrector)
        void addForcingFlux
        (
            volVectorField& HbyA,
            const volScalarField& rAU
        ) const;

        //- Force and torque on each particle for the fluid state U, after
        //  the last corrector of a fluid pass; the inner-momentum history
        //  moves on only with acceptLoads()
        List<load> hydrodynamicLoads
        (
            const volVectorField& U,
            const scalar rhoFluid
        );

        //- The loads of the last hydrodynamicLoads() call are the step's:
        //  their inner momenta become the history of the next step
        void acceptLoads();

        //- Particles of the current step
        const List<ibParticle>& particles() const
        {
            return particles_;
        }

        const volScalarField& alphaS() const
        {
            return alphaS_;
        }

        const volVectorField& forcing() const
        {
            return forcing_;
        }

        const periodicImages& periodic() const
        {
            return periodic_;
        }

        //- The level-set calibrations made so far (calibrateLevelSets)
        const levelSetSolidFraction& levelSet() const
        {
            return levelSet_;
        }

        //- Cell size h = cbrt(smallest cell volume) [m] (the calibration
        //  assumes uniform cubic cells; the constructor warns otherwise)
        scalar cellSize() const
        {
            return h_;
        }

        //- Fluid-particle coupling (automatic | semiImplicit | explicit)
        const word& coupling() const
        {
            return coupling_;
        }

        //- Semi-implicit relaxation over the step (exponential |
        //  backwardEuler)
        const word& couplingRelaxation() const
        {
            return couplingRelaxation_;
        }

        //- Whether the loads of this step are linearised in the particle
        //  velocity (load::dragCoeff): set by the suspension each step
        void lineariseLoads(const bool linearise)
        {
            lineariseLoads_ = linearise;
        }

        //- Thread CPU time of update()'s particle loop on this rank, summed
        scalar geometryCpuTime() const
        {
            return geometryCpuTime_;
        }

        //- Largest number of fluid passes per step (semi-implicit)
        label couplingIterations() const
        {
            return couplingIterations_;
        }

        //- Tolerance of the coupling iterations
        scalar couplingTolerance() const
        {
            return couplingTolerance_;
        }

        //- Viscous number nu dt/h^2 of the current time step
        scalar viscousNumber() const
        {
            return nu_*mesh_.time().deltaTValue()/(h_*h_);
        }

        //- Solid volume of each particle, sum_i alpha_pi V_i (collective)
        List<scalar> particleVolumes() const;

        //- Inner-momentum history, for restart
        void innerMomentum
        (
            List<vector>& momentum,
            List<vector>& angularMomentum,
            bool& valid
        ) const;

        void setInnerMomentum
        (
            const List<vector>& momentum,
            const List<vector>& angularMomentum,
            const bool valid
        );
};

} // End namespace Foam

#endif

// ************************************************************************* //

/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Class
    Foam::particleSuspension

Description
    The coupling of the fluid solver to libdem (src/dem).

    Reads constant/suspensionProperties, builds the DEM system (particles,
    the mesh's planar wall patches as DEM walls, rigid groups, contact law
    with the fluid's quantities handed over as a dem::FluidContext) and the
    optional shear cell (shearCell), and each fluid step
      - drives the shear cell and chooses the coupling (beginStep),
      - hands the particles to the immersed boundary (ibParticles),
      - holds the hydrodynamic loads over the DEM sub-steps and advances
        the DEM by the fluid step (advance),
      - keeps the DEM walls moving with the wall patches' velocities.

    The DEM state is replicated: every rank advances the same system with
    the same (reduced) loads. At write times the DEM state and the immersed
    boundary's inner-momentum history go to <time>/uniform/suspension/, from
    which a restart continues exactly. Input errors stop the run with
    FatalIOError naming file, keyword and value (doc/inputChecks.md).

SourceFiles
    particleSuspension.C
    particleSuspensionInput.C
    particleSuspensionOutput.C
    particleSuspensionRestart.C
    meshWalls.C

\*---------------------------------------------------------------------------*/

#ifndef particleSuspension_H
#define particleSuspension_H

#include "fvMesh.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "immersedBoundary.H"
#include "semiImplicitCoupling.H"
#include "shearCell.H"

#include <memory>

namespace dem
{
    class System;
}

namespace particleIO
{
    class ParticleSeriesWriter;
    class ContactNetworkWriter;
    class TimeSeriesWriter;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

struct particleRow;

class particleSuspension
:
    public regIOobject
{
    // Private data

        const fvMesh& mesh_;

        //- constant/suspensionProperties
        IOdictionary dict_;

        //- The immersed boundary (options: the 'immersedBoundary' entry)
        immersedBoundary ib_;

        //- Fluid density [kg/m^3] and dynamic viscosity [Pa s]
        scalar rhoFluid_;
        scalar etaFluid_;

        //- The DEM system
        std::unique_ptr<dem::System> dem_;

        //- Mesh wall patch behind each DEM wall
        labelList wallPatches_;

        //- Global particle id of each DEM particle (all particles now)
        labelList ids_;

        //- Hydrodynamic loads of the last step (for output)
        List<immersedBoundary::load> loads_;

        //- Largest contact overlap / d seen in this run (log only)
        scalar maxOverlapOverD_;

        //- Whether the mismatch left by a single coupling pass per step
        //  (couplingIterations 1) has been warned of (log only: once a run)
        bool warnedSinglePassMismatch_;

        //- Coupling iterations of the semi-implicit coupling (this step)
        semiImplicitCoupling coupling_;


        //- The shear cell (optional 'shearCell' entry; null without)
        std::unique_ptr<shearCell> shearCell_;

        // Output (master rank only): postProcessing/particles.{h5,xdmf},
        // postProcessing/contacts.{h5,xdmf} at write times, and per-particle
        // time series postProcessing/particleSeries/particle_<id>.dat

            std::unique_ptr<particleIO::ParticleSeriesWriter> particleWriter_;
            std::unique_ptr<particleIO::ContactNetworkWriter> contactWriter_;
            std::unique_ptr<particleIO::TimeSeriesWriter> seriesWriter_;


    // Private member functions

        //- Build the DEM system from the dictionary
        void buildSystem(const scalar kinematicViscosity);

        //- DEM particles from the rows of the 'particles' entry
        void addParticles(const dictionary& pDict, const UList<particleRow>&);

        //- DEM rigid groups from the 'rigidGroups' entry
        void addRigidGroups(const label nParticles);

        //- DEM walls from the mesh's planar wall patches
        void addMeshWalls();

        //- Validate the DEM set-up (errors on the dictionary they are about)
        void initialiseSystem(const dictionary& pDict);

        //- The smallest sphere against the mesh spacing: d/h < 2 is a
        //  FatalIOError (not represented), d/h < 4 a warning
        void checkResolution(const dictionary& pDict) const;

        //- Update the DEM walls' velocities from U on the wall patches
        void updateWallVelocities(const volVectorField& U);

        //- system.advance(dt), a libdem error (a solve that did not
        //  converge, a bad value) as a FatalError naming the time instead
        //  of an uncaught exception (std::terminate, abort)
        void advanceDEM(dem::System& system, const scalar dt) const;

        //- Read the restart state of the start time, if any
        void readRestart();

        //- Rotational response time rho_p d^2/(60 eta_f) of the smallest
        //  particle outside rigid groups (GREAT when there is none)
        scalar rotationalResponseTime() const;

        //- Directory of the restart state of the current time
        fileName stateDir() const;

        //- Open the output writers (continuing the series on a restart)
        void openOutput();

        //- Write this step's output
        void writeOutput();

public:

    TypeName("particleSuspension");

    // Constructors

        //- Construct from the mesh and the fluid's kinematic viscosity
        particleSuspension
        (
            const fvMesh& mesh,
            const scalar kinematicViscosity
        );

    //- Destructor
    virtual ~particleSuspension();


    // Member functions

        //- Fluid density [kg/m^3]
        scalar rhoFluid() const
        {
            return rhoFluid_;
        }

        //- The immersed boundary
        immersedBoundary& ib()
        {
            return ib_;
        }

        //- The DEM system
        const dem::System& demSystem() const
        {
            return *dem_;
        }

        //- Particles for the immersed boundary (positions wrapped), with
        //  the current pass's target velocities
        List<ibParticle> ibParticles() const;

        //- The shear cell (nullptr without a 'shearCell' entry)
        const shearCell* shearCellPtr() const
        {
            return shearCell_.get();
        }

        //- Start a fluid step: the shear cell's plates and walls, and the
        //  coupling (explicit or semi-implicit) of this step
        void beginStep(volVectorField& U);

        //- Whether the current step couples semi-implicitly (beginStep)
        bool semiImplicitStep() const
        {
            return coupling_.active();
        }

        //- Hydrodynamic loads of the last step
        const List<immersedBoundary::load>& loads() const
        {
            return loads_;
        }

        //- Dynamic viscosity of the fluid [Pa s]
        scalar etaFluid() const
        {
            return etaFluid_;
        }

        //- Advance the DEM over the current fluid step with the loads of
        //  fluid pass 'pass' (1, 2, ...). Returns true when the step is
        //  done; false in a semi-implicit step whose particles' mean
        //  motion differs from the target the fluid was forced with: the
        //  fluid pass is then to be repeated with the new targets
        //  (ibParticles), the DEM state is unchanged
        bool advance
        (
            const UList<immersedBoundary::load>& loads,
            const volVectorField& U,
            const label pass
        );

        //- Write the restart state (at write times)
        virtual bool writeObject
        (
            IOstream::streamFormat fmt,
            IOstream::versionNumber ver,
            IOstream::compressionType cmp,
            const bool valid
        ) const;

        virtual bool writeData(Ostream&) const
        {
            return true;
        }
};

} // End namespace Foam

#endif

// ************************************************************************* //

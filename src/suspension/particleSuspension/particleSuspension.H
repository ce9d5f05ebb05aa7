/*---------------------------------------------------------------------------*\
  suspensionFoam: particle-resolved CFD-DEM for dense suspensions
-------------------------------------------------------------------------------
Class
    Foam::particleSuspension

Description
    The coupling of the fluid solver to libdem (src/dem).

    Reads constant/suspensionProperties, builds the DEM system (particles,
    the mesh's planar wall patches as DEM walls, rigid groups, contact law),
    and each fluid step
      - hands the particles to the immersed boundary (ibParticles),
      - holds the hydrodynamic loads over the DEM sub-steps and advances
        the DEM by the fluid step (advance); the DEM sub-step comes from
        the collision time, never from the fluid Courant number,
      - keeps the DEM walls moving with the wall patches' velocities.

    The DEM state is replicated: every rank advances the same system with
    the same (reduced) loads, so the state is identical on all ranks.

    Restart: at every write time the whole DEM state (libdem checkpoint,
    contact history included) and the immersed boundary's inner-momentum
    history are written to <time>/uniform/suspension/; a run started from
    that time reads them back and continues exactly.

    Input errors (unknown keywords, missing entries, non-physical values,
    overlapping particles, particles outside the domain) stop the run with
    FatalIOError naming file, keyword and value.

SourceFiles
    particleSuspension.C
    particleSuspensionInput.C
    particleSuspensionOutput.C
    meshWalls.C

\*---------------------------------------------------------------------------*/

#ifndef particleSuspension_H
#define particleSuspension_H

#include "fvMesh.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "immersedBoundary.H"
#include "semiImplicitCoupling.H"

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

        //- Coupling iterations of the semi-implicit coupling (this step)
        semiImplicitCoupling coupling_;


        // Shear cell (optional 'shearCell' entry): two rigid groups (the
        // plates) driven at -+U/2 in x with U = gammaDot x gap, the gap
        // between the planes through their sphere centres; the wall
        // patches below and above move with them

            scalar gammaDot_;
            label bottomPlate_, topPlate_;
            label bottomWallPatch_, topWallPatch_;

        // Output (master rank only): postProcessing/particles.{h5,xdmf},
        // postProcessing/contacts.{h5,xdmf} at write times, and per-particle
        // time series postProcessing/particleSeries/particle_<id>.dat

            std::unique_ptr<particleIO::ParticleSeriesWriter> particleWriter_;
            std::unique_ptr<particleIO::ContactNetworkWriter> contactWriter_;
            std::unique_ptr<particleIO::TimeSeriesWriter> seriesWriter_;


    // Private member functions

        //- Build the DEM system from the dictionary
        void buildSystem(const scalar kinematicViscosity);

        //- DEM walls from the mesh's planar wall patches
        void addMeshWalls();

        //- Read the optional 'shearCell' entry
        void readShearCell();

        //- Update the DEM walls' velocities from U on the wall patches
        void updateWallVelocities(const volVectorField& U);

        //- Read the restart state of the start time, if any
        void readRestart();

        //- Checks of the shear-cell set-up (readShearCell)
        void checkShearCell(const dictionary& d) const;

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

        //- Shear cell: the plate groups (-1 without a shearCell entry)
        label bottomPlate() const
        {
            return bottomPlate_;
        }

        label topPlate() const
        {
            return topPlate_;
        }

        //- Imposed shear rate of the shear cell [1/s]
        scalar gammaDot() const
        {
            return gammaDot_;
        }

        //- Mean y of a rigid group's member centres [m]
        scalar groupCentreY(const label g) const;

        //- Shear cell: set the plate and wall velocities from the current
        //  gap (beginStep)
        void updateShearCell(volVectorField& U);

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

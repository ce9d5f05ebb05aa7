// particleIO -- time series of particle snapshots: one HDF5 file + an XDMF index for ParaView.
//
//   particleIO::ParticleSeriesWriter w("postProcessing/particles");   // particles.h5 + particles.xdmf
//   particleIO::Snapshot s;
//   s.n = ids.size(); s.id = ids; s.radius = radius; s.position = x; ...
//   w.writeSnapshot(t, s);
//
// Layout (doc/particleIO.md): /step_<k> groups (k = 000000, 000001, ...) with attribute `time`
// and datasets id (int64, N), radius (N), position, velocity, angularVelocity,
// hydrodynamicForce, contactForce (N x 3 float64 each), connectivity (int64, N: 0..N-1, the
// vertex cells for ParaView) and the extra fields.
// After every snapshot the HDF5 file is flushed and closed and the XDMF file is rewritten
// (temporary file + rename), so a reader always sees a complete series.
// Writes happen from the calling process only (call it on one MPI rank); MPI is never used.
#pragma once

#include "particleIO/Common.hpp"
#include "particleIO/StepSeriesWriter.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace particleIO {

// One snapshot of n particles. All arrays are views (see DoubleArray) and must have n rows;
// radius is scalar, the others are vectors (3 components). Units are the caller's (SI in
// suspensionFoam: m, m/s, rad/s, N).
struct Snapshot {
    std::size_t n = 0;
    IdArray id;
    DoubleArray radius;
    DoubleArray position;
    DoubleArray velocity;
    DoubleArray angularVelocity;
    DoubleArray hydrodynamicForce;
    DoubleArray contactForce;
    std::vector<NamedField> extra;  // more per-particle fields (n rows, 1/3/9 components)
};

class ParticleSeriesWriter : public StepSeriesWriter {
public:
    // basePath "dir/name": writes dir/name.h5 and dir/name.xdmf (dir is created if missing).
    // With truncateAfterTime (restart from t0), Append mode then truncateAfter(t0).
    explicit ParticleSeriesWriter(const std::string& basePath, OpenMode mode = OpenMode::Create,
                                  std::optional<double> truncateAfterTime = std::nullopt);
    ~ParticleSeriesWriter();
    ParticleSeriesWriter(ParticleSeriesWriter&&) noexcept;
    ParticleSeriesWriter& operator=(ParticleSeriesWriter&&) noexcept;

    // Appends snapshot /step_<k> at `time` (must be after the last written time). Checks every
    // array size first (IOError naming the field, its size and n) and writes nothing on error.
    void writeSnapshot(double time, const Snapshot& snapshot);

    // truncateAfter (restart), size, times, h5Path, xdmfPath: see StepSeriesWriter

    // Dataset names of the built-in fields, in the order listed above.
    static const std::vector<std::string>& builtinFields();
};

} // namespace particleIO

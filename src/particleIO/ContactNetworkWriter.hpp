// particleIO -- the contact (force) network for ParaView: every contact is a line segment
// between the two particle centres, with cell data. One HDF5 file + an XDMF index, same scheme
// as ParticleSeriesWriter (doc/particleIO.md).
//
// Per step /step_<k> (attribute `time`), for M contacts:
//   points (2M x 3)  endpoints: row 2i = pointA of contact i, row 2i+1 = pointB
//   connectivity (M x 2, int64)  {2i, 2i+1}
//   normalForce, tangentialForce, lubricationForce (M)  magnitudes
//   state (M, int32)  0 = rolling/stuck, 1 = sliding
//   idA, idB (M, int64)  particle ids
//   + extra per-contact fields.
#pragma once

#include "particleIO/Common.hpp"
#include "particleIO/StepSeriesWriter.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace particleIO {

enum ContactState : int { Stuck = 0, Sliding = 1 };

struct Contact {
    std::int64_t idA = 0, idB = 0;
    // Segment endpoints, normally the two centres. For a pair across a periodic boundary pass
    // pointB = minimumImage(centreA, centreB, period) (or any image the caller prefers, e.g.
    // with a Lees-Edwards shift), so the segment does not span the box.
    Vec3 pointA{}, pointB{};
    double normalForce = 0.0;       // |F_n|      [N]
    double tangentialForce = 0.0;   // |F_t|      [N]
    double lubricationForce = 0.0;  // |F_lub|    [N]
    int state = Stuck;              // ContactState
};

// The image of b nearest to a in a box periodic in direction d where period[d] > 0
// (period[d] <= 0: not periodic in d).
Vec3 minimumImage(const Vec3& a, const Vec3& b, const Vec3& period);

class ContactNetworkWriter : public StepSeriesWriter {
public:
    // basePath "dir/name": writes dir/name.h5 and dir/name.xdmf. truncateAfterTime as for
    // ParticleSeriesWriter (Append, then truncateAfter).
    explicit ContactNetworkWriter(const std::string& basePath, OpenMode mode = OpenMode::Create,
                                  std::optional<double> truncateAfterTime = std::nullopt);
    ~ContactNetworkWriter();
    ContactNetworkWriter(ContactNetworkWriter&&) noexcept;
    ContactNetworkWriter& operator=(ContactNetworkWriter&&) noexcept;

    // Appends one step. extra: per-contact fields with contacts.size() rows (1/3/9 components).
    void writeSnapshot(double time, const std::vector<Contact>& contacts, const std::vector<NamedField>& extra = {});

    // truncateAfter, size, times, h5Path, xdmfPath: see StepSeriesWriter

    static const std::vector<std::string>& builtinFields();
};

} // namespace particleIO

// particleIO -- ContactNetworkWriter. See ContactNetworkWriter.hpp.
#include "particleIO/ContactNetworkWriter.hpp"
#include "particleIO/internal/StepSeries.hpp"

#include <cmath>

namespace particleIO {

using internal::DatasetInfo;
using internal::DatasetWrite;
using internal::DType;
using internal::StepInfo;

namespace {

const char* const kFormat = "particleIO.ContactNetwork";

void writeGrid(std::ostream& os, const StepInfo& s, const std::string& h5Name) {
    const std::uint64_t m = s.datasets.count("connectivity") ? s.datasets.at("connectivity").rows : 0;
    internal::writeElementGrid(os, s, h5Name, "Polyline", 2, "points", m, "Cell");
}

} // namespace

Vec3 minimumImage(const Vec3& a, const Vec3& b, const Vec3& period) {
    Vec3 r = b;
    for (int d = 0; d < 3; ++d)
        if (period[d] > 0.0) r[d] = b[d] - period[d] * std::round((b[d] - a[d]) / period[d]);
    return r;
}

const std::vector<std::string>& ContactNetworkWriter::builtinFields() {
    static const std::vector<std::string> names = {"points",           "connectivity", "normalForce", "tangentialForce",
                                                   "lubricationForce", "state",        "idA",         "idB"};
    return names;
}

ContactNetworkWriter::ContactNetworkWriter(const std::string& basePath, OpenMode mode,
                                           std::optional<double> truncateAfterTime)
    : StepSeriesWriter(std::make_unique<internal::StepSeries>(basePath, kFormat, "contacts", &writeGrid,
                                                              truncateAfterTime ? OpenMode::Append : mode),
                       truncateAfterTime) {}

ContactNetworkWriter::~ContactNetworkWriter() = default;
ContactNetworkWriter::ContactNetworkWriter(ContactNetworkWriter&&) noexcept = default;
ContactNetworkWriter& ContactNetworkWriter::operator=(ContactNetworkWriter&&) noexcept = default;

void ContactNetworkWriter::writeSnapshot(double time, const std::vector<Contact>& contacts,
                                         const std::vector<NamedField>& extra) {
    const std::string& file = series_->h5Path();
    const std::size_t m = contacts.size();
    internal::checkExtraFields(extra, builtinFields(), m, "there are " + std::to_string(m) + " contacts", file);

    std::vector<double> points(6 * m), fn(m), ft(m), fl(m);
    std::vector<std::int64_t> conn(2 * m), idA(m), idB(m);
    std::vector<std::int32_t> state(m);
    for (std::size_t i = 0; i < m; ++i) {
        const Contact& c = contacts[i];
        if (c.state != Stuck && c.state != Sliding)
            throw IOError("particleIO: contact " + std::to_string(i) + " (particles " + std::to_string(c.idA) + ", " +
                          std::to_string(c.idB) + ") for '" + file + "' has state " + std::to_string(c.state) +
                          " (0 = stuck, 1 = sliding)");
        for (int d = 0; d < 3; ++d) {
            points[6 * i + d] = c.pointA[d];
            points[6 * i + 3 + d] = c.pointB[d];
        }
        conn[2 * i] = static_cast<std::int64_t>(2 * i);
        conn[2 * i + 1] = static_cast<std::int64_t>(2 * i + 1);
        fn[i] = c.normalForce;
        ft[i] = c.tangentialForce;
        fl[i] = c.lubricationForce;
        state[i] = c.state;
        idA[i] = c.idA;
        idB[i] = c.idB;
    }
    std::vector<DatasetWrite> ds = {
        {"points", DatasetInfo{DType::Float64, 2 * m, 3}, points.data()},
        {"connectivity", DatasetInfo{DType::Int64, m, 2}, conn.data()},
        {"normalForce", DatasetInfo{DType::Float64, m, 1}, fn.data()},
        {"tangentialForce", DatasetInfo{DType::Float64, m, 1}, ft.data()},
        {"lubricationForce", DatasetInfo{DType::Float64, m, 1}, fl.data()},
        {"state", DatasetInfo{DType::Int32, m, 1}, state.data()},
        {"idA", DatasetInfo{DType::Int64, m, 1}, idA.data()},
        {"idB", DatasetInfo{DType::Int64, m, 1}, idB.data()},
    };
    for (const NamedField& f : extra)
        ds.push_back({f.name, DatasetInfo{DType::Float64, m, f.values.components()}, f.values.data()});
    series_->writeStep(time, ds);
}

} // namespace particleIO

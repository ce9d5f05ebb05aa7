// particleIO -- ParticleSeriesWriter. See ParticleSeriesWriter.hpp.
#include "particleIO/ParticleSeriesWriter.hpp"
#include "particleIO/internal/StepSeries.hpp"


namespace particleIO {

using internal::DatasetInfo;
using internal::DatasetWrite;
using internal::DType;
using internal::StepInfo;

namespace {

const char* const kFormat = "particleIO.ParticleSeries";

void writeGrid(std::ostream& os, const StepInfo& s, const std::string& h5Name) {
    const std::uint64_t n = s.datasets.count("position") ? s.datasets.at("position").rows : 0;
    internal::writeElementGrid(os, s, h5Name, "Polyvertex", 1, "position", n, "Node");
}

void checkRows(const DoubleArray& a, const std::string& name, std::size_t n, int components, const std::string& file) {
    if (a.rows() != n || (n > 0 && a.data() == nullptr))
        throw IOError("particleIO: field '" + name + "' for '" + file + "' has " + std::to_string(a.rows()) +
                      " rows but the snapshot has n = " + std::to_string(n) + " particles");
    if (components > 0 && a.components() != components)
        throw IOError("particleIO: field '" + name + "' for '" + file + "' has " + std::to_string(a.components()) +
                      " components, expected " + std::to_string(components));
}

} // namespace

const std::vector<std::string>& ParticleSeriesWriter::builtinFields() {
    static const std::vector<std::string> names = {"id",           "radius",          "position",
                                                   "velocity",     "angularVelocity", "hydrodynamicForce",
                                                   "contactForce", "connectivity"};
    return names;
}

ParticleSeriesWriter::ParticleSeriesWriter(const std::string& basePath, OpenMode mode,
                                           std::optional<double> truncateAfterTime)
    : StepSeriesWriter(std::make_unique<internal::StepSeries>(basePath, kFormat, "particles", &writeGrid,
                                                              truncateAfterTime ? OpenMode::Append : mode),
                       truncateAfterTime) {}

ParticleSeriesWriter::~ParticleSeriesWriter() = default;
ParticleSeriesWriter::ParticleSeriesWriter(ParticleSeriesWriter&&) noexcept = default;
ParticleSeriesWriter& ParticleSeriesWriter::operator=(ParticleSeriesWriter&&) noexcept = default;

void ParticleSeriesWriter::writeSnapshot(double time, const Snapshot& s) {
    const std::string& file = series_->h5Path();
    const std::size_t n = s.n;
    if (s.id.size() != n || (n > 0 && !s.id.hasData()))
        throw IOError("particleIO: field 'id' for '" + file + "' has " + std::to_string(s.id.size()) +
                      " rows but the snapshot has n = " + std::to_string(n) + " particles");
    checkRows(s.radius, "radius", n, 1, file);
    checkRows(s.position, "position", n, 3, file);
    checkRows(s.velocity, "velocity", n, 3, file);
    checkRows(s.angularVelocity, "angularVelocity", n, 3, file);
    checkRows(s.hydrodynamicForce, "hydrodynamicForce", n, 3, file);
    checkRows(s.contactForce, "contactForce", n, 3, file);
    internal::checkExtraFields(s.extra, builtinFields(), n,
                               "the snapshot has n = " + std::to_string(n) + " particles", file);

    std::vector<std::int64_t> ids(n), conn(n);
    for (std::size_t i = 0; i < n; ++i) {
        ids[i] = s.id[i];
        conn[i] = static_cast<std::int64_t>(i);
    }

    auto dbl = [n](const std::string& name, const DoubleArray& a) {
        return DatasetWrite{name, DatasetInfo{DType::Float64, n, a.components()}, a.data()};
    };
    std::vector<DatasetWrite> ds = {
        {"id", DatasetInfo{DType::Int64, n, 1}, ids.data()},
        dbl("radius", s.radius),
        dbl("position", s.position),
        dbl("velocity", s.velocity),
        dbl("angularVelocity", s.angularVelocity),
        dbl("hydrodynamicForce", s.hydrodynamicForce),
        dbl("contactForce", s.contactForce),
        {"connectivity", DatasetInfo{DType::Int64, n, 1}, conn.data()},
    };
    for (const NamedField& f : s.extra) ds.push_back(dbl(f.name, f.values));
    series_->writeStep(time, ds);
}

} // namespace particleIO

// particleIO -- StepSeriesWriter. See StepSeriesWriter.hpp.
#include "particleIO/StepSeriesWriter.hpp"
#include "particleIO/internal/StepSeries.hpp"

namespace particleIO {

StepSeriesWriter::StepSeriesWriter(std::unique_ptr<internal::StepSeries> series,
                                   std::optional<double> truncateAfterTime)
    : series_(std::move(series)) {
    if (truncateAfterTime) series_->truncateAfter(*truncateAfterTime);
}

StepSeriesWriter::~StepSeriesWriter() = default;
StepSeriesWriter::StepSeriesWriter(StepSeriesWriter&&) noexcept = default;
StepSeriesWriter& StepSeriesWriter::operator=(StepSeriesWriter&&) noexcept = default;

std::size_t StepSeriesWriter::truncateAfter(double t0) { return series_->truncateAfter(t0); }

std::size_t StepSeriesWriter::size() const { return series_->steps().size(); }

std::vector<double> StepSeriesWriter::times() const {
    std::vector<double> t;
    for (const auto& s : series_->steps()) t.push_back(s.time);
    return t;
}

const std::string& StepSeriesWriter::h5Path() const { return series_->h5Path(); }
const std::string& StepSeriesWriter::xdmfPath() const { return series_->xdmfPath(); }

} // namespace particleIO

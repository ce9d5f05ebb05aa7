// particleIO -- what ParticleSeriesWriter and ContactNetworkWriter have in common: one HDF5
// file of /step_<k> groups plus its XDMF index (internal::StepSeries), restart truncation and
// the queries on the written steps.
#pragma once

#include "particleIO/Common.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace particleIO {

namespace internal {
class StepSeries;
}

class StepSeriesWriter {
public:
    // Restart: removes every step with time > t0, keeps the others. Returns how many went.
    std::size_t truncateAfter(double t0);

    std::size_t size() const;           // steps in the series
    std::vector<double> times() const;  // their times, ascending
    const std::string& h5Path() const;
    const std::string& xdmfPath() const;

protected:
    // With truncateAfterTime (restart from t0) the series must have been opened in Append
    // mode; the steps after t0 are removed.
    StepSeriesWriter(std::unique_ptr<internal::StepSeries> series, std::optional<double> truncateAfterTime);
    ~StepSeriesWriter();
    StepSeriesWriter(StepSeriesWriter&&) noexcept;
    StepSeriesWriter& operator=(StepSeriesWriter&&) noexcept;

    std::unique_ptr<internal::StepSeries> series_;
};

} // namespace particleIO

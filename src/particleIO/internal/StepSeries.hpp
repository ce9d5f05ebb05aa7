// particleIO (internal) -- an HDF5 file holding a time series of groups /step_<k>, each with
// attribute `time`, plus the XDMF file beside it that lists the steps as a temporal collection.
// Shared by ParticleSeriesWriter and ContactNetworkWriter. Not installed, not for users.
#pragma once

#include "particleIO/Common.hpp"

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace particleIO::internal {

enum class DType { Float64, Int64, Int32 };

// One dataset of a step: `rows` x `components` values (rank 1 when components == 1).
struct DatasetInfo {
    DType type = DType::Float64;
    std::uint64_t rows = 0;
    int components = 1;
};

struct StepInfo {
    long index = 0;        // k of /step_<k>
    std::string group;     // "step_000012"
    double time = 0.0;
    std::map<std::string, DatasetInfo> datasets;  // by name
};

// Data of one dataset to write. `data` points at rows*components values of `type`.
struct DatasetWrite {
    std::string name;
    DatasetInfo info;
    const void* data = nullptr;
};

// Writes the <Grid> of one step into the XDMF file; h5Name is the HDF5 file name relative to
// the XDMF file.
using GridWriter = void (*)(std::ostream& os, const StepInfo& step, const std::string& h5Name);

class StepSeries {
public:
    // basePath "dir/name" -> files dir/name.h5 and dir/name.xdmf. formatTag is stored as root
    // attribute `particleIO_format` and checked on Append.
    StepSeries(const std::string& basePath, std::string formatTag, std::string collectionName,
               GridWriter gridWriter, OpenMode mode);

    const std::string& h5Path() const { return h5Path_; }
    const std::string& xdmfPath() const { return xdmfPath_; }
    const std::vector<StepInfo>& steps() const { return steps_; }

    // Writes a new step (time must exceed the last time), flushes and closes the file, then
    // rewrites the XDMF file.
    void writeStep(double time, const std::vector<DatasetWrite>& datasets);

    // Drops every step with time > t0 (XDMF first, then the HDF5 groups). Returns how many.
    std::size_t truncateAfter(double t0);

    // Rewrites the XDMF file (temporary file + rename) from the step index.
    void writeXdmf() const;

private:
    void createNew();
    void openExisting();

    std::string h5Path_, xdmfPath_, h5Name_;
    std::string formatTag_, collectionName_;
    GridWriter gridWriter_;
    std::vector<StepInfo> steps_;
};

// Helpers for grid writers.
std::string formatDouble(double v);  // round-trip ("%.17g")
std::string xmlEscape(const std::string& s);
// <DataItem ...>h5Name:/group/name</DataItem> for a dataset of the step.
void writeDataItem(std::ostream& os, const StepInfo& step, const std::string& name, const std::string& h5Name,
                   const std::string& indent);
// <Attribute> elements for every dataset of the step not listed in `skip`, in name order.
void writeAttributes(std::ostream& os, const StepInfo& step, const std::vector<std::string>& skip,
                     const char* center, const std::string& h5Name, const std::string& indent);

// Topology and Geometry of a step without elements: 0 cells and one placeholder point at the
// origin, given inline. Tested with ParaView 5.11: a DataItem of size 0 makes the Xdmf2 reader
// fail (and an empty inline one aborts Xdmf3); a Geometry without DataItem crashes Xdmf2 once
// another file was read in the same session.
void writeEmptyGrid(std::ostream& os, const char* topologyType, int nodesPerElement, const std::string& indent);

// Writes `text` to `path` atomically: a temporary file beside it, then rename, so a reader
// sees the old or the new file, never a partial one. Throws IOError naming the file.
void writeFileAtomically(const std::string& path, const std::string& text);

// One step's <Grid> of n elements with explicit connectivity (Xdmf3 makes no cells for a
// Polyvertex topology without it): topology `topologyType` with `nodesPerElement` nodes,
// geometry from dataset `pointsName`, the other datasets as attributes centred on `center`
// ("Node" or "Cell"); n = 0 writes writeEmptyGrid's placeholder.
void writeElementGrid(std::ostream& os, const StepInfo& step, const std::string& h5Name,
                      const char* topologyType, int nodesPerElement, const std::string& pointsName,
                      std::uint64_t n, const char* center);

// Validates an extra field name (see NamedField); throws IOError naming `file` otherwise.
void checkFieldName(const std::string& name, const std::vector<std::string>& reserved, const std::string& file);

// Validates the extra fields of a step: names (checkFieldName), no name twice, 1, 3 or 9
// components, `rows` rows each; `rowsAre` ends the row-count message ("there are 5 contacts").
void checkExtraFields(const std::vector<NamedField>& extra, const std::vector<std::string>& reserved,
                      std::size_t rows, const std::string& rowsAre, const std::string& file);

} // namespace particleIO::internal

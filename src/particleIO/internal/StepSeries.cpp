// particleIO (internal) -- HDF5 step series + XDMF index. See StepSeries.hpp.
#include "particleIO/internal/StepSeries.hpp"
#include "particleIO/internal/Hdf5.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace fs = std::filesystem;

namespace particleIO::internal {

namespace {

const char* const kFormatAttr = "particleIO_format";
const char* const kVersionAttr = "particleIO_version";
const std::int64_t kVersion = 1;

std::string stepName(long k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "step_%06ld", k);
    return buf;
}

// k for a name "step_<digits>", -1 otherwise.
long parseStepName(const std::string& s) {
    const std::string prefix = "step_";
    if (s.size() <= prefix.size() || s.compare(0, prefix.size(), prefix) != 0) return -1;
    long k = 0;
    for (std::size_t i = prefix.size(); i < s.size(); ++i) {
        if (s[i] < '0' || s[i] > '9') return -1;
        if (k > 100000000L) return -1;
        k = 10 * k + (s[i] - '0');
    }
    return k;
}

hid_t fileType(DType t) {
    switch (t) {
    case DType::Float64: return H5T_IEEE_F64LE;
    case DType::Int64: return H5T_STD_I64LE;
    case DType::Int32: return H5T_STD_I32LE;
    }
    return H5T_IEEE_F64LE;
}

hid_t memType(DType t) {
    switch (t) {
    case DType::Float64: return H5T_NATIVE_DOUBLE;
    case DType::Int64: return H5T_NATIVE_INT64;
    case DType::Int32: return H5T_NATIVE_INT32;
    }
    return H5T_NATIVE_DOUBLE;
}

// Names of the links in a group, in name order.
std::vector<std::string> linkNames(hid_t loc, const std::string& file, const std::string& where) {
    H5G_info_t info;
    check(H5Gget_info(loc, &info), "H5Gget_info", file, where);
    std::vector<std::string> names;
    names.reserve(info.nlinks);
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        ssize_t len = H5Lget_name_by_idx(loc, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        if (len < 0) throw hdf5Error("H5Lget_name_by_idx", file, where);
        std::string name(static_cast<std::size_t>(len) + 1, '\0');
        if (H5Lget_name_by_idx(loc, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0)
            throw hdf5Error("H5Lget_name_by_idx", file, where);
        name.resize(static_cast<std::size_t>(len));
        names.push_back(name);
    }
    return names;
}

void writeStringAttr(hid_t loc, const char* name, const std::string& value, const std::string& file) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy", file);
    check(H5Tset_size(type, std::max<std::size_t>(value.size(), 1)), "H5Tset_size", file);
    check(H5Tset_strpad(type, H5T_STR_NULLPAD), "H5Tset_strpad", file);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate", file);
    Handle attr(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "H5Acreate2", file, name);
    check(H5Awrite(attr, type, value.c_str()), "H5Awrite", file, name);
}

// Value of a string attribute; false when there is no such attribute or it is not a string.
bool readStringAttr(hid_t loc, const char* name, std::string& value, const std::string& file) {
    htri_t exists = H5Aexists(loc, name);
    if (exists < 0) throw hdf5Error("H5Aexists", file, name);
    if (exists == 0) return false;
    Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, "H5Aopen", file, name);
    Handle type(H5Aget_type(attr), H5Tclose, "H5Aget_type", file, name);
    if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0) return false;
    std::size_t size = H5Tget_size(type);
    std::string buf(size + 1, '\0');
    check(H5Aread(attr, type, buf.data()), "H5Aread", file, name);
    value.assign(buf.c_str());
    return true;
}

void writeScalarAttr(hid_t loc, const char* name, hid_t ftype, hid_t mtype, const void* v, const std::string& file,
                     const std::string& where) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate", file);
    Handle attr(H5Acreate2(loc, name, ftype, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "H5Acreate2", file,
                where + "@" + name);
    check(H5Awrite(attr, mtype, v), "H5Awrite", file, where + "@" + name);
}

DType classify(hid_t type, const std::string& file, const std::string& where) {
    H5T_class_t cls = H5Tget_class(type);
    std::size_t size = H5Tget_size(type);
    if (cls == H5T_FLOAT && size == 8) return DType::Float64;
    if (cls == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_2 && size == 8) return DType::Int64;
    if (cls == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_2 && size == 4) return DType::Int32;
    throw IOError("particleIO: dataset '" + where + "' in '" + file +
                  "' has an unsupported type (expected float64, int64 or int32)");
}

} // namespace

// ---------------------------------------------------------------------------------------------

StepSeries::StepSeries(const std::string& basePath, std::string formatTag, std::string collectionName,
                       GridWriter gridWriter, OpenMode mode)
    : formatTag_(std::move(formatTag)), collectionName_(std::move(collectionName)), gridWriter_(gridWriter) {
    if (basePath.empty()) throw IOError("particleIO: empty output path for " + formatTag_);
    fs::path base(basePath);
    if (!base.has_filename()) throw IOError("particleIO: output path '" + basePath + "' names no file");
    h5Path_ = basePath + ".h5";
    xdmfPath_ = basePath + ".xdmf";
    h5Name_ = base.filename().string() + ".h5";

    fs::path dir = base.parent_path();
    if (!dir.empty()) {
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec || !fs::is_directory(dir))
            throw IOError("particleIO: cannot create directory '" + dir.string() + "' for '" + h5Path_ +
                          "': " + (ec ? ec.message() : std::string("not a directory")));
    }

    ErrorSilencer quiet;
    std::error_code ec;
    if (mode == OpenMode::Append && fs::exists(h5Path_, ec))
        openExisting();
    else
        createNew();
}

void StepSeries::createNew() {
    steps_.clear();
    writeXdmf();  // an empty collection first, so the old XDMF never points into the new file
    Handle fapl = fileAccessList(h5Path_);
    Handle file(H5Fcreate(h5Path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, "H5Fcreate", h5Path_);
    writeStringAttr(file, kFormatAttr, formatTag_, h5Path_);
    writeScalarAttr(file, kVersionAttr, H5T_STD_I64LE, H5T_NATIVE_INT64, &kVersion, h5Path_, "/");
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush", h5Path_);
    file.close("H5Fclose", h5Path_);
}

void StepSeries::openExisting() {
    const std::string& f = h5Path_;
    htri_t isH5 = H5Fis_hdf5(f.c_str());
    if (isH5 <= 0)
        throw IOError("particleIO: cannot append to '" + f + "': " +
                      (isH5 == 0 ? std::string("not an HDF5 file (corrupt or truncated?)")
                                 : "H5Fis_hdf5 failed: " + hdf5Message()));
    Handle fapl = fileAccessList(f);
    Handle file(H5Fopen(f.c_str(), H5F_ACC_RDWR, fapl), H5Fclose, "H5Fopen (read-write)", f);

    std::string tag;
    if (!readStringAttr(file, kFormatAttr, tag, f))
        throw IOError("particleIO: cannot append to '" + f + "': not written by particleIO (no root attribute '" +
                      kFormatAttr + "')");
    if (tag != formatTag_)
        throw IOError("particleIO: cannot append to '" + f + "': it holds '" + tag + "', expected '" + formatTag_ +
                      "'");

    std::vector<std::string> incomplete;
    steps_.clear();
    for (const std::string& name : linkNames(file, f, "/")) {
        long k = parseStepName(name);
        if (k < 0) continue;
        Handle g(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose, "H5Gopen2", f, name);
        htri_t hasTime = H5Aexists(g, "time");
        if (hasTime < 0) throw hdf5Error("H5Aexists", f, name + "@time");
        if (hasTime == 0) {  // `time` is written last: a step without it was interrupted
            incomplete.push_back(name);
            continue;
        }
        StepInfo s;
        s.index = k;
        s.group = name;
        {
            Handle a(H5Aopen(g, "time", H5P_DEFAULT), H5Aclose, "H5Aopen", f, name + "@time");
            check(H5Aread(a, H5T_NATIVE_DOUBLE, &s.time), "H5Aread", f, name + "@time");
        }
        for (const std::string& dname : linkNames(g, f, name)) {
            const std::string where = name + "/" + dname;
            Handle d(H5Dopen2(g, dname.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2", f, where);
            Handle t(H5Dget_type(d), H5Tclose, "H5Dget_type", f, where);
            Handle sp(H5Dget_space(d), H5Sclose, "H5Dget_space", f, where);
            int rank = H5Sget_simple_extent_ndims(sp);
            hsize_t dims[2] = {0, 0};
            if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(sp, dims, nullptr) < 0)
                throw IOError("particleIO: dataset '" + where + "' in '" + f + "' has rank " + std::to_string(rank) +
                              " (expected 1 or 2)");
            DatasetInfo info;
            info.type = classify(t, f, where);
            info.rows = dims[0];
            info.components = rank == 1 ? 1 : static_cast<int>(dims[1]);
            s.datasets[dname] = info;
        }
        steps_.push_back(std::move(s));
    }
    std::sort(steps_.begin(), steps_.end(), [](const StepInfo& a, const StepInfo& b) { return a.index < b.index; });
    for (std::size_t i = 1; i < steps_.size(); ++i)
        if (!(steps_[i].time > steps_[i - 1].time))
            throw IOError("particleIO: corrupt series '" + f + "': time of " + steps_[i].group + " (" +
                          formatDouble(steps_[i].time) + ") is not after that of " + steps_[i - 1].group + " (" +
                          formatDouble(steps_[i - 1].time) + ")");
    for (const std::string& name : incomplete)
        check(H5Ldelete(file, name.c_str(), H5P_DEFAULT), "H5Ldelete", f, name);
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush", f);
    file.close("H5Fclose", f);
    writeXdmf();
}

void StepSeries::writeStep(double time, const std::vector<DatasetWrite>& datasets) {
    const std::string& f = h5Path_;
    if (!std::isfinite(time)) throw IOError("particleIO: time " + formatDouble(time) + " for '" + f + "' is not finite");
    if (!steps_.empty() && !(time > steps_.back().time))
        throw IOError("particleIO: time " + formatDouble(time) + " for '" + f + "' is not after the last written time " +
                      formatDouble(steps_.back().time) + " (on a restart, call truncateAfter(restartTime) first)");

    ErrorSilencer quiet;
    StepInfo s;
    s.index = steps_.empty() ? 0 : steps_.back().index + 1;
    s.group = stepName(s.index);
    s.time = time;

    Handle fapl = fileAccessList(f);
    Handle file(H5Fopen(f.c_str(), H5F_ACC_RDWR, fapl), H5Fclose, "H5Fopen (read-write)", f);
    htri_t exists = H5Lexists(file, s.group.c_str(), H5P_DEFAULT);
    if (exists < 0) throw hdf5Error("H5Lexists", f, s.group);
    if (exists > 0) check(H5Ldelete(file, s.group.c_str(), H5P_DEFAULT), "H5Ldelete", f, s.group);  // stale
    try {
        Handle g(H5Gcreate2(file, s.group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "H5Gcreate2", f,
                 s.group);
        for (const DatasetWrite& w : datasets) {
            const std::string where = s.group + "/" + w.name;
            hsize_t dims[2] = {static_cast<hsize_t>(w.info.rows), static_cast<hsize_t>(w.info.components)};
            int rank = w.info.components == 1 ? 1 : 2;
            Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose, "H5Screate_simple", f, where);
            Handle d(H5Dcreate2(g, w.name.c_str(), fileType(w.info.type), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose, "H5Dcreate2", f, where);
            if (w.info.rows > 0)
                check(H5Dwrite(d, memType(w.info.type), H5S_ALL, H5S_ALL, H5P_DEFAULT, w.data), "H5Dwrite", f, where);
            d.close("H5Dclose", f, where);
            s.datasets[w.name] = w.info;
        }
        // `time` last: it marks the step complete.
        writeScalarAttr(g, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time, f, s.group);
        g.close("H5Gclose", f, s.group);
        check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush", f);
        file.close("H5Fclose", f);
    } catch (...) {
        if (file.valid()) {
            H5Ldelete(file, s.group.c_str(), H5P_DEFAULT);  // best effort: leave no half-written step
            H5Eclear2(H5E_DEFAULT);
        }
        throw;
    }
    steps_.push_back(std::move(s));
    writeXdmf();
}

std::size_t StepSeries::truncateAfter(double t0) {
    std::vector<StepInfo> keep, drop;
    for (const StepInfo& s : steps_) (s.time > t0 ? drop : keep).push_back(s);
    if (drop.empty()) return 0;
    steps_ = keep;
    writeXdmf();  // first: a reader must never see steps that are about to disappear

    ErrorSilencer quiet;
    const std::string& f = h5Path_;
    Handle fapl = fileAccessList(f);
    Handle file(H5Fopen(f.c_str(), H5F_ACC_RDWR, fapl), H5Fclose, "H5Fopen (read-write)", f);
    for (const StepInfo& s : drop) check(H5Ldelete(file, s.group.c_str(), H5P_DEFAULT), "H5Ldelete", f, s.group);
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush", f);
    file.close("H5Fclose", f);
    return drop.size();
}

void StepSeries::writeXdmf() const {
    std::ostringstream os;
    os << "<?xml version=\"1.0\" ?>\n"
       << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
       << "<Xdmf Version=\"2.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
       << "  <Domain>\n"
       << "    <Grid Name=\"" << xmlEscape(collectionName_) << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const StepInfo& s : steps_) gridWriter_(os, s, h5Name_);
    os << "    </Grid>\n"
       << "  </Domain>\n"
       << "</Xdmf>\n";
    const std::string text = os.str();

    writeFileAtomically(xdmfPath_, text);
}

// ---------------------------------------------------------------------------------------------

std::string formatDouble(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

void writeDataItem(std::ostream& os, const StepInfo& step, const std::string& name, const std::string& h5Name,
                   const std::string& indent) {
    const DatasetInfo& d = step.datasets.at(name);
    os << indent << "<DataItem Dimensions=\"" << d.rows;
    if (d.components != 1) os << ' ' << d.components;
    os << "\" NumberType=\"" << (d.type == DType::Float64 ? "Float" : "Int") << "\" Precision=\""
       << (d.type == DType::Int32 ? 4 : 8) << "\" Format=\"HDF\">" << xmlEscape(h5Name) << ":/" << step.group << '/'
       << name << "</DataItem>\n";
}

void writeAttributes(std::ostream& os, const StepInfo& step, const std::vector<std::string>& skip,
                     const char* center, const std::string& h5Name, const std::string& indent) {
    for (const auto& [name, d] : step.datasets) {
        if (std::find(skip.begin(), skip.end(), name) != skip.end()) continue;
        const char* type = d.components == 1 ? "Scalar" : d.components == 3 ? "Vector" : d.components == 9 ? "Tensor" : nullptr;
        if (!type) continue;  // not representable in XDMF 2; still in the HDF5 file
        os << indent << "<Attribute Name=\"" << xmlEscape(name) << "\" AttributeType=\"" << type << "\" Center=\""
           << center << "\">\n";
        writeDataItem(os, step, name, h5Name, indent + "  ");
        os << indent << "</Attribute>\n";
    }
}

void writeFileAtomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw IOError("particleIO: cannot open '" + tmp + "' for writing: " + std::strerror(errno));
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw IOError("particleIO: write to '" + tmp + "' failed");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        int e = errno;
        std::remove(tmp.c_str());
        throw IOError("particleIO: cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(e));
    }
}

void writeElementGrid(std::ostream& os, const StepInfo& s, const std::string& h5Name,
                      const char* topologyType, int nodesPerElement, const std::string& pointsName,
                      std::uint64_t n, const char* center) {
    const std::string in = "      ";
    os << in << "<Grid Name=\"" << s.group << "\" GridType=\"Uniform\">\n"
       << in << "  <Time Value=\"" << formatDouble(s.time) << "\"/>\n";
    if (n == 0 || !s.datasets.count(pointsName) || !s.datasets.count("connectivity")) {
        writeEmptyGrid(os, topologyType, nodesPerElement, in + "  ");
    } else {
        os << in << "  <Topology TopologyType=\"" << topologyType << "\" NumberOfElements=\"" << n
           << "\" NodesPerElement=\"" << nodesPerElement << "\">\n";
        writeDataItem(os, s, "connectivity", h5Name, in + "    ");
        os << in << "  </Topology>\n" << in << "  <Geometry GeometryType=\"XYZ\">\n";
        writeDataItem(os, s, pointsName, h5Name, in + "    ");
        os << in << "  </Geometry>\n";
        writeAttributes(os, s, {pointsName, "connectivity"}, center, h5Name, in + "  ");
    }
    os << in << "</Grid>\n";
}

void writeEmptyGrid(std::ostream& os, const char* topologyType, int nodesPerElement, const std::string& indent) {
    os << indent << "<Topology TopologyType=\"" << topologyType << "\" NumberOfElements=\"0\" NodesPerElement=\""
       << nodesPerElement << "\"/>\n"
       << indent << "<Geometry GeometryType=\"XYZ\">\n"
       << indent << "  <DataItem Dimensions=\"1 3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">0 0 0</DataItem>\n"
       << indent << "</Geometry>\n";
}

void checkFieldName(const std::string& name, const std::vector<std::string>& reserved, const std::string& file) {
    bool ok = !name.empty() && std::isalpha(static_cast<unsigned char>(name[0]));
    for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ok)
        throw IOError("particleIO: extra field name '" + name + "' for '" + file +
                      "' is invalid (letters, digits and '_' only, starting with a letter)");
    if (std::find(reserved.begin(), reserved.end(), name) != reserved.end())
        throw IOError("particleIO: extra field name '" + name + "' for '" + file + "' clashes with a built-in field");
}

void checkExtraFields(const std::vector<NamedField>& extra, const std::vector<std::string>& reserved,
                      std::size_t rows, const std::string& rowsAre, const std::string& file) {
    std::set<std::string> seen;
    for (const NamedField& f : extra) {
        checkFieldName(f.name, reserved, file);
        if (!seen.insert(f.name).second)
            throw IOError("particleIO: extra field '" + f.name + "' for '" + file + "' is given twice");
        const int c = f.values.components();
        if (c != 1 && c != 3 && c != 9)
            throw IOError("particleIO: extra field '" + f.name + "' for '" + file + "' has " + std::to_string(c) +
                          " components (1, 3 or 9 allowed)");
        if (f.values.rows() != rows || (rows > 0 && f.values.data() == nullptr))
            throw IOError("particleIO: field '" + f.name + "' for '" + file + "' has " +
                          std::to_string(f.values.rows()) + " rows but " + rowsAre);
    }
}

} // namespace particleIO::internal

#include "dem/Checkpoint.hpp"
#include "dem/Errors.hpp"
#include "dem/System.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>

namespace dem {

namespace {

void putD(std::ostream& os, double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, " %a", v);
    os << buf;
}
// A contact-law description with every 'key=<number>' rewritten as the
// shortest decimal that reads back to the same double (ContactLaw::describe)
std::string decimalLaw(const std::string& law)
{
    std::string out;
    std::size_t i = 0;
    while (i < law.size()) {
        const char c = law[i];
        out += c;
        ++i;
        if (c != '=') continue;
        const std::size_t j = law.find_first_of(",)", i);
        const std::string tok = law.substr(i, j == std::string::npos ? std::string::npos : j - i);
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (!tok.empty() && end != tok.c_str() && *end == '\0') {
            out += formatDouble(v);
            i += tok.size();
        }
    }
    return out;
}

void putV(std::ostream& os, const Vec3& v) { putD(os, v.x()); putD(os, v.y()); putD(os, v.z()); }

class Reader {
public:
    explicit Reader(std::istream& is) : is_(is) {}
    std::string word()
    {
        std::string w;
        if (!(is_ >> w)) inputError("checkpoint: unexpected end of file");
        return w;
    }
    void expect(const std::string& w)
    {
        const std::string got = word();
        if (got != w) inputError("checkpoint: expected '" + w + "', found '" + got + "'");
    }
    double d()
    {
        const std::string w = word();
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (end == w.c_str() || *end != '\0') inputError("checkpoint: bad number '" + w + "'");
        return v;
    }
    long l()
    {
        const std::string w = word();
        char* end = nullptr;
        const long v = std::strtol(w.c_str(), &end, 10);
        if (end == w.c_str() || *end != '\0') inputError("checkpoint: bad integer '" + w + "'");
        return v;
    }
    Vec3 v() { const double a = d(), b = d(), c = d(); return Vec3(a, b, c); }
    std::string line()
    {
        std::string s;
        std::getline(is_ >> std::ws, s);
        return s;
    }

private:
    std::istream& is_;
};

void putHistory(std::ostream& os, const ContactState& h, unsigned fields)
{
    os << ' ' << int(h.touching) << ' ' << int(h.sliding);
    if (fields & HistTangentialDisplacement) putV(os, h.zt);
    if (fields & HistNormalCoefficients) { putD(os, h.kn); putD(os, h.dn); }
}
ContactState getHistory(Reader& r, unsigned fields)
{
    ContactState h;
    h.touching = static_cast<std::uint8_t>(r.l());
    h.sliding = static_cast<std::uint8_t>(r.l());
    if (fields & HistTangentialDisplacement) h.zt = r.v();
    if (fields & HistNormalCoefficients) { h.kn = r.d(); h.dn = r.d(); }
    return h;
}

} // namespace

void Checkpoint::write(const System& s, std::ostream& os)
{
    if (!s.initialised_) inputError("checkpoint: the system is not initialised (call initialise() or advance())");
    const ParticleStore& P = s.P_;
    const unsigned fields = s.law_.historyFields();
    os << "libdem-checkpoint " << version << '\n';
    os << "law " << s.law_.describe() << '\n';
    os << "history-fields " << fields << '\n';
    os << "sizes " << P.size() << ' ' << s.groups_.size() << ' ' << s.walls_.size() << '\n';
    os << "step " << s.step_ << " builds " << s.nl_.builds();
    os << " time"; putD(os, s.time_);
    os << " dt"; putD(os, s.dt_);
    os << " skin"; putD(os, s.skin_);
    os << '\n';
    for (std::size_t i = 0; i < P.size(); ++i) {
        os << "p " << i;
        putD(os, P.radius[i]);
        putD(os, P.density[i]);
        putV(os, P.x[i]);
        putV(os, P.v[i]);
        putV(os, P.w[i]);
        putD(os, P.q[i].w()); putD(os, P.q[i].x()); putD(os, P.q[i].y()); putD(os, P.q[i].z());
        putV(os, P.fContact[i]);
        putV(os, P.tContact[i]);
        putV(os, P.fExt[i]);
        putV(os, P.tExt[i]);
        putV(os, s.nl_.reference()[i]);
        os << '\n';
    }
    for (std::size_t g = 0; g < s.groups_.size(); ++g) {
        const RigidGroup& G = s.groups_[g];
        os << "g " << g << ' ' << G.members.size();
        putV(os, G.velocity);
        putV(os, G.prescribed);
        putV(os, G.load);
        putV(os, G.displacement);
        // version 2: rotation state (0 = fixed rotation; 1 = X, q (w x y z), L, Omega)
        os << ' ' << int(G.rotates);
        if (G.rotates) {
            putV(os, G.com);
            putD(os, G.orientation.w()); putD(os, G.orientation.x());
            putD(os, G.orientation.y()); putD(os, G.orientation.z());
            putV(os, G.angularMomentum);
            putV(os, G.omega);
        }
        os << '\n';
    }
    for (std::size_t w = 0; w < s.walls_.size(); ++w) {
        os << "w " << w;
        putV(os, s.walls_[w].point);
        putV(os, s.walls_[w].velocity);
        os << '\n';
    }
    // pair histories of touching contacts, ascending (i, j)
    std::size_t n = 0;
    for (std::size_t k = 0; k < s.nl_.numPairs(); ++k) n += s.nl_.history(k).touching ? 1 : 0;
    os << "pairs " << n << '\n';
    for (std::size_t i = 0; i < P.size(); ++i)
        for (std::size_t k = s.nl_.begin(i); k < s.nl_.end(i); ++k) {
            const ContactState& h = s.nl_.history(k);
            if (!h.touching) continue;
            os << i << ' ' << s.nl_.partner(k);
            putHistory(os, h, fields);
            os << '\n';
        }
    n = 0;
    for (const auto& h : s.wallHist_) n += h.touching ? 1 : 0;
    os << "wallcontacts " << n << '\n';
    const std::size_t nw = s.walls_.size();
    for (std::size_t i = 0; i < P.size(); ++i)
        for (std::size_t w = 0; w < nw; ++w) {
            const ContactState& h = s.wallHist_[i * nw + w];
            if (!h.touching) continue;
            os << i << ' ' << w;
            putHistory(os, h, fields);
            os << '\n';
        }
    os << "end\n";
    if (!os) inputError("checkpoint: write failed");
}

void Checkpoint::read(System& s, std::istream& is)
{
    Reader r(is);
    r.expect("libdem-checkpoint");
    const long ver = r.l();
    if (ver < 1 || ver > version)
        inputError("checkpoint version", static_cast<double>(ver), "is not supported (expected 1 to 3)");
    s.initialise();   // validates the set-up, derives masses, lists, dt
    r.expect("law");
    std::string law = r.line();
    // before version 3 the reynolds lubrication had no integration option: it was explicit
    const std::string lubTag = "lubrication=" + std::string(ReynoldsLubrication::typeName) + "(";
    if (ver < 3 && law.find(lubTag) != std::string::npos && !law.empty() && law.back() == ')')
        law.insert(law.size() - 1, ",integration=explicit");
    // Checkpoints before the decimal law text hold hex floats: compare the
    // numbers as doubles, whichever way they are written
    law = decimalLaw(law);
    if (law != s.law_.describe())
        inputError("checkpoint: contact law '" + law + "' differs from the system's '" + s.law_.describe() + "'");
    r.expect("history-fields");
    const unsigned fields = static_cast<unsigned>(r.l());
    r.expect("sizes");
    ParticleStore& P = s.P_;
    const long np = r.l(), ng = r.l(), nw = r.l();
    if (np != static_cast<long>(P.size()) || ng != static_cast<long>(s.groups_.size()) ||
        nw != static_cast<long>(s.walls_.size()))
        inputError("checkpoint: sizes (particles, groups, walls) = (" + std::to_string(np) + ", " +
                   std::to_string(ng) + ", " + std::to_string(nw) + ") differ from the system's");
    r.expect("step");
    s.step_ = r.l();
    r.expect("builds");
    const long builds = r.l();
    r.expect("time");
    s.time_ = r.d();
    r.expect("dt");
    s.dt_ = r.d();
    r.expect("skin");
    const double skin = r.d();
    if (skin != s.skin_) inputError("checkpoint: skin", skin, "differs from the system's " + formatDouble(s.skin_));
    std::vector<Vec3> xref(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {
        r.expect("p");
        if (r.l() != static_cast<long>(i)) inputError("checkpoint: particle records out of order");
        const double R = r.d(), rho = r.d();
        if (R != P.radius[i] || rho != P.density[i])
            inputError("checkpoint: radius/density of particle " + std::to_string(i) + " differ from the system's");
        P.x[i] = r.v();
        P.v[i] = r.v();
        P.w[i] = r.v();
        const double qw = r.d(), qx = r.d(), qy = r.d(), qz = r.d();
        P.q[i] = Quat(qw, qx, qy, qz);
        P.fContact[i] = r.v();
        P.tContact[i] = r.v();
        P.fExt[i] = r.v();
        P.tExt[i] = r.v();
        xref[i] = r.v();
    }
    for (std::size_t g = 0; g < s.groups_.size(); ++g) {
        r.expect("g");
        if (r.l() != static_cast<long>(g)) inputError("checkpoint: group records out of order");
        if (r.l() != static_cast<long>(s.groups_[g].members.size()))
            inputError("checkpoint: member count of rigid group " + std::to_string(g) + " differs");
        RigidGroup& G = s.groups_[g];
        G.velocity = r.v();
        G.prescribed = r.v();
        G.load = r.v();
        G.displacement = r.v();
        const long rot = ver >= 2 ? r.l() : 0;
        if (rot != static_cast<long>(G.rotates))
            inputError("checkpoint: rotation mode of rigid group " + std::to_string(g) + " differs from the system's");
        if (G.rotates) {
            G.com = r.v();
            const double qw = r.d(), qx = r.d(), qy = r.d(), qz = r.d();
            G.orientation = Quat(qw, qx, qy, qz);
            G.angularMomentum = r.v();
            G.omega = r.v();
        }
    }
    for (std::size_t w = 0; w < s.walls_.size(); ++w) {
        r.expect("w");
        if (r.l() != static_cast<long>(w)) inputError("checkpoint: wall records out of order");
        s.walls_[w].point = r.v();
        s.walls_[w].velocity = r.v();
    }
    // neighbour list: built at the current positions without wrapping, with twice the skin
    // so that it stays valid until the rebuild scheduled by the stored reference positions
    s.nl_ = NeighbourList();
    s.nl_.setCutoff(s.law_.extraCutoff(), s.skin_);
    s.nl_.reference() = xref;
    s.nl_.build(P.x, P.radius, P.group, s.box_, 2.0 * s.skin_, true);
    s.nl_.setBuilds(builds);
    r.expect("pairs");
    const long npairs = r.l();
    for (long c = 0; c < npairs; ++c) {
        const long i = r.l(), j = r.l();
        const ContactState h = getHistory(r, fields);
        const long k = (i >= 0 && j >= 0 && i < np && j < np)
                           ? s.nl_.find(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) : -1;
        if (k < 0)
            inputError("checkpoint: contact (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") is not a neighbour pair");
        s.nl_.history(static_cast<std::size_t>(k)) = h;
    }
    r.expect("wallcontacts");
    const long nwc = r.l();
    for (auto& h : s.wallHist_) h.reset();
    for (long c = 0; c < nwc; ++c) {
        const long i = r.l(), w = r.l();
        const ContactState h = getHistory(r, fields);
        if (i < 0 || i >= np || w < 0 || w >= nw) inputError("checkpoint: bad wall contact record");
        s.wallHist_[static_cast<std::size_t>(i * nw + w)] = h;
    }
    r.expect("end");
    s.collectLubricatedPairs();   // the first implicit half step uses the pairs at these positions
    s.initialised_ = true;
}

// Written to '<path>.tmp' and renamed: a failed or interrupted write (full disk, kill) never
// leaves a truncated checkpoint under the final name.
void Checkpoint::writeFile(const System& s, const std::string& path)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::trunc);
        if (!f) throw IOError("checkpoint file '" + tmp + "' cannot be opened for writing: " + std::strerror(errno));
        write(s, f);
        errno = 0;
        f.flush();
        if (!f) {
            // the system's reason (ENOSPC: "No space left on device") when it set one
            const int e = errno;
            std::remove(tmp.c_str());
            throw IOError("writing the checkpoint file '" + tmp + "' failed: " +
                          (e ? std::strerror(e) : "disk full?") + " (nothing renamed)");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        throw IOError("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(e));
    }
}

void Checkpoint::readFile(System& s, const std::string& path)
{
    std::ifstream f(path);
    if (!f) inputError("checkpoint file '" + path + "' cannot be opened");
    read(s, f);
}

} // namespace dem

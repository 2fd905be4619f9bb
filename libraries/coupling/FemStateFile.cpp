#include "coupling/FemStateFile.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/Dictionary.hpp"
#include "core/InputError.hpp"

namespace softgrain::coupling {
namespace {

constexpr char magic[] = "softgrain fem.state 1\n";

class Writer {
public:
    void raw(const void* data, std::size_t bytes) { buffer_.append(static_cast<const char*>(data), bytes); }
    void number(double v) { raw(&v, sizeof v); }
    void count(std::uint64_t n) { raw(&n, sizeof n); }
    void array(const std::vector<double>& v) { count(v.size()); raw(v.data(), v.size() * sizeof(double)); }
    void nodal(const fem::NodalVectors& v) { array(v.x); array(v.y); array(v.z); }
    template <class Matrix> void matrix(const Matrix& m) { raw(m.data(), sizeof(double) * m.size()); }
    const std::string& bytes() const { return buffer_; }

private:
    std::string buffer_;
};

class Reader {
public:
    Reader(std::string bytes, std::string file) : bytes_(std::move(bytes)), file_(std::move(file)) {}
    void raw(void* data, std::size_t bytes)
    {
        if (at_ + bytes > bytes_.size()) throw core::InputError({file_, 0}, "", "truncated restart file (a write was interrupted?)");
        std::memcpy(data, bytes_.data() + at_, bytes);
        at_ += bytes;
    }
    double number() { double v; raw(&v, sizeof v); return v; }
    std::uint64_t count()
    {
        std::uint64_t n;
        raw(&n, sizeof n);
        if (n > (bytes_.size() - at_) / sizeof(double) + 1) throw core::InputError({file_, 0}, "", "corrupt restart file: a length beyond the file's end");
        return n;
    }
    std::vector<double> array() { std::vector<double> v(count()); raw(v.data(), v.size() * sizeof(double)); return v; }
    fem::NodalVectors nodal() { fem::NodalVectors v; v.x = array(); v.y = array(); v.z = array(); return v; }
    template <class Matrix> void matrix(Matrix& m) { raw(m.data(), sizeof(double) * m.size()); }
    void requireEnd() const
    {
        if (at_ != bytes_.size()) throw core::InputError({file_, 0}, "", "unexpected data after the end of the restart state");
    }

private:
    std::string bytes_;
    std::string file_;
    std::size_t at_ = 0;
};

} // namespace

void writeFemState(const std::filesystem::path& file, const fem::SolverState& s)
{
    Writer w;
    w.raw(magic, sizeof magic - 1);
    w.number(s.time);
    w.number(s.previousStep);
    w.count(static_cast<std::uint64_t>(s.stepCount));
    w.nodal(s.position);
    w.nodal(s.velocity);
    w.nodal(s.previousExternalForce);
    w.count(s.elementRotation.size());
    for (const auto& q : s.elementRotation) w.matrix(q.coeffs());
    w.array(s.eigenstrainSensitivity);
    w.array(s.previousEigenstrain);
    w.count(s.rigidBodies.size());
    for (const auto& b : s.rigidBodies) {
        w.matrix(b.centre);
        w.matrix(b.rotation);
        w.matrix(b.velocity);
        w.matrix(b.angularVelocity);
    }
    const auto& e = s.energy;
    for (double v : {e.internal, e.hourglass, e.kinetic, e.externalWork, e.eigenstrainWork, e.damping, e.hourglassDissipation, e.initial}) w.number(v);
    w.number(s.previousKinetic);
    core::writeFileAtomically(file, w.bytes());
}

fem::SolverState readFemState(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw core::InputError({file.string(), 0}, "", "cannot open the membrane restart state");
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string bytes = buffer.str();
    if (bytes.compare(0, sizeof magic - 1, magic) != 0) throw core::InputError({file.string(), 0}, "", "not a softgrain fem.state file");
    Reader r(bytes.substr(sizeof magic - 1), file.string());
    fem::SolverState s;
    s.time = r.number();
    s.previousStep = r.number();
    s.stepCount = static_cast<std::int64_t>(r.count());
    s.position = r.nodal();
    s.velocity = r.nodal();
    s.previousExternalForce = r.nodal();
    s.elementRotation.resize(r.count());
    for (auto& q : s.elementRotation) r.matrix(q.coeffs());
    s.eigenstrainSensitivity = r.array();
    s.previousEigenstrain = r.array();
    s.rigidBodies.resize(r.count());
    for (auto& b : s.rigidBodies) {
        r.matrix(b.centre);
        r.matrix(b.rotation);
        r.matrix(b.velocity);
        r.matrix(b.angularVelocity);
    }
    auto& e = s.energy;
    for (double* v : {&e.internal, &e.hourglass, &e.kinetic, &e.externalWork, &e.eigenstrainWork, &e.damping, &e.hourglassDissipation, &e.initial}) *v = r.number();
    s.previousKinetic = r.number();
    r.requireEnd();
    return s;
}

} // namespace softgrain::coupling

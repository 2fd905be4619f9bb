#pragma once
// Little binary writer and reader for the restart files (<time>/fem.state, <time>/dem.state):
// raw doubles in the machine's own byte order, lengths before arrays, every read checked against
// the end of the data so that a truncated or corrupt file is an InputError, never a crash.
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/InputError.hpp"
#include "fem/ExplicitSolver.hpp"

namespace softgrain::coupling {

class Writer {
public:
    void raw(const void* data, std::size_t bytes) { buffer_.append(static_cast<const char*>(data), bytes); }
    void number(double v) { raw(&v, sizeof v); }
    void count(std::uint64_t n) { word(n); }
    void word(std::uint64_t n) { raw(&n, sizeof n); }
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
        if (bytes == 0) return;   // an empty array's data() may be null, which memcpy must not get
        std::memcpy(data, bytes_.data() + at_, bytes);
        at_ += bytes;
    }
    double number() { double v; raw(&v, sizeof v); return v; }
    // A length, written before what it counts: every counted item takes at least `itemBytes`, so
    // a length that the rest of the file cannot hold is corrupt (and never sizes an allocation).
    std::uint64_t count(std::size_t itemBytes = sizeof(double))
    {
        const std::uint64_t n = word();
        if (itemBytes > 0 && n > (bytes_.size() - at_) / itemBytes) throw error("a length beyond the file's end");
        return n;
    }
    // A 64-bit word that is not a length (a step count): no bound but its type's.
    std::uint64_t word() { std::uint64_t n; raw(&n, sizeof n); return n; }
    // An integer stored as a double (indices, flags); anything else, NaN included, is corrupt:
    // converting it would be undefined behaviour.
    long long integer(const char* what, long long lowest, long long highest)
    {
        const double v = number();
        if (!(v >= static_cast<double>(lowest) && v <= static_cast<double>(highest)) || v != static_cast<double>(static_cast<long long>(v)))
            throw error(std::string(what) + " is not an integer from " + std::to_string(lowest) + " to " + std::to_string(highest));
        return static_cast<long long>(v);
    }
    core::InputError error(const std::string& what) const { return core::InputError({file_, 0}, "", "corrupt restart file: " + what); }
    std::vector<double> array() { std::vector<double> v(count()); raw(v.data(), v.size() * sizeof(double)); return v; }
    fem::NodalVectors nodal()
    {
        fem::NodalVectors v;
        v.x = array(); v.y = array(); v.z = array();
        if (v.y.size() != v.x.size() || v.z.size() != v.x.size()) throw error("x, y and z of a nodal vector of different lengths");
        return v;
    }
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


} // namespace softgrain::coupling

#include "io/StateFiles.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/InputError.hpp"

namespace softgrain::io {
namespace {

using core::InputError;

constexpr const char* particleColumns = "chamber material radius[m] mass[kg] x y z[m] vx vy vz[m/s] wx wy wz[rad/s]";
constexpr const char* membraneColumns = "x y z[m] vx vy vz[m/s]";

// Reads the header (comment lines, then the count) and then exactly `count` rows of numbers.
class TableReader {
public:
    TableReader(std::istream& in, std::string name, const std::string& kind) : name_(std::move(name)), in_(in)
    {
        if (!in_) throw InputError({name_, 0}, "", "cannot open the " + kind + " file");
        std::string line;
        while (std::getline(in_, line)) {
            ++line_;
            // The first line must be the header, also when it is not a comment at all (a bare
            // count first would otherwise be read as a file of another kind or version).
            if (line_ == 1 && (line.empty() || line[0] != '#' || line.find("softgrain " + kind) == std::string::npos))
                throw InputError({name_, 1}, "", "expected the header '# softgrain " + kind + " 1', found '" + line + "'");
            if (line.empty() || line[0] == '#') continue;
            std::istringstream items(line);
            long long n = -1;
            if (!(items >> n) || n < 0) throw InputError({name_, line_}, "", "expected the " + kind + " count, found '" + line + "'");
            count_ = static_cast<std::size_t>(n);
            return;
        }
        throw InputError({name_, line_}, "", "unexpected end of file before the " + kind + " count");
    }
    std::size_t count() const { return count_; }

    // The next row's numbers; throws unless there are exactly `columns` finite numbers.
    const std::vector<double>& row(std::size_t columns)
    {
        std::string line;
        if (!std::getline(in_, line)) throw InputError({name_, line_}, "", "unexpected end of file (truncated?): expected " + std::to_string(count_) + " rows");
        ++line_;
        values_.clear();
        std::istringstream items(line);
        double v;
        while (items >> v) values_.push_back(v);
        if (!items.eof() || values_.size() != columns)
            throw InputError({name_, line_}, "", "expected " + std::to_string(columns) + " numbers, found '" + line + "'");
        for (double x : values_)
            if (!std::isfinite(x)) throw InputError({name_, line_}, "", "a value is not finite (NaN or infinity)");
        return values_;
    }
    InputError error(const std::string& message) const { return InputError({name_, line_}, "", message); }
    void requireEnd()
    {
        std::string line;
        while (std::getline(in_, line))
            if (line.find_first_not_of(" \t\r") != std::string::npos)
                throw InputError({name_, line_ + 1}, "", "more rows than the count " + std::to_string(count_) + " at the top");
    }

private:
    std::string name_;
    std::istream& in_;
    int line_ = 0;
    std::size_t count_ = 0;
    std::vector<double> values_;
};

void appendNumber(std::string& out, double v)
{
    char buffer[32];
    const int n = std::snprintf(buffer, sizeof buffer, "%.17g", v);
    out.append(buffer, static_cast<std::size_t>(n));
}

} // namespace

void writeParticles(const std::filesystem::path& file, const dem::ParticleData& p)
{
    std::string text = "# softgrain particles 1\n# columns: " + std::string(particleColumns) + "\n" + std::to_string(p.size()) + "\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
        text += std::to_string(p.chamber[i]) + ' ' + std::to_string(p.material[i]);
        for (double v : {p.radius[i], p.mass[i], p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]}) {
            text += ' ';
            appendNumber(text, v);
        }
        text += '\n';
    }
    core::writeFileAtomically(file, text);
}

dem::ParticleData readParticles(const std::filesystem::path& file, std::size_t materialCount)
{
    std::ifstream in(file);
    return readParticles(in, file.string(), materialCount);
}

dem::ParticleData readParticles(std::istream& in, const std::string& name, std::size_t materialCount)
{
    TableReader reader(in, name, "particles");
    // Both indices are stored as int: larger values are refused, not converted (which would be
    // undefined behaviour).
    const double materials = static_cast<double>(std::min<std::size_t>(materialCount, std::numeric_limits<int>::max()));
    const double chambers = std::numeric_limits<int>::max();
    dem::ParticleData p;
    // The count is not trusted for memory (a corrupt one would reserve gigabytes): a little
    // ahead, then the arrays grow with the rows actually there.
    p.reserve(std::min<std::size_t>(reader.count(), 1u << 12));
    for (std::size_t i = 0; i < reader.count(); ++i) {
        const auto& r = reader.row(13);
        if (r[0] != std::floor(r[0]) || r[0] < 0 || r[0] > chambers)
            throw reader.error("the chamber must be an integer from 0 to " + std::to_string(std::numeric_limits<int>::max()));
        if (r[1] != std::floor(r[1]) || r[1] < 0 || r[1] >= materials) {
            if (materials == 0) throw reader.error("a particle, but the case defines no particle material");
            throw reader.error("the material index must be an integer from 0 to " + std::to_string(static_cast<long long>(materials) - 1));
        }
        if (!(r[2] > 0) || !(r[3] > 0)) throw reader.error("radius and mass must be positive");
        p.x.push_back(r[4]); p.y.push_back(r[5]); p.z.push_back(r[6]);
        p.vx.push_back(r[7]); p.vy.push_back(r[8]); p.vz.push_back(r[9]);
        p.wx.push_back(r[10]); p.wy.push_back(r[11]); p.wz.push_back(r[12]);
        p.fx.push_back(0); p.fy.push_back(0); p.fz.push_back(0);
        p.tx.push_back(0); p.ty.push_back(0); p.tz.push_back(0);
        p.radius.push_back(r[2]);
        p.mass.push_back(r[3]);
        p.inertia.push_back(0.4 * r[3] * r[2] * r[2]);
        p.material.push_back(static_cast<int>(r[1]));
        p.chamber.push_back(static_cast<int>(r[0]));
    }
    reader.requireEnd();
    return p;
}

void writeMembrane(const std::filesystem::path& file, const MembraneState& s)
{
    std::string text = "# softgrain membrane 1\n# columns: " + std::string(membraneColumns) + "\n" + std::to_string(s.position.size()) + "\n";
    for (std::size_t i = 0; i < s.position.size(); ++i) {
        for (double v : {s.position.x[i], s.position.y[i], s.position.z[i], s.velocity.x[i], s.velocity.y[i], s.velocity.z[i]}) {
            appendNumber(text, v);
            text += ' ';
        }
        text.back() = '\n';
    }
    core::writeFileAtomically(file, text);
}

MembraneState readMembrane(const std::filesystem::path& file, std::size_t expectedNodes)
{
    std::ifstream in(file);
    return readMembrane(in, file.string(), expectedNodes);
}

MembraneState readMembrane(std::istream& in, const std::string& name, std::size_t expectedNodes)
{
    TableReader reader(in, name, "membrane");
    if (reader.count() != expectedNodes)
        throw reader.error("has " + std::to_string(reader.count()) + " nodes but constant/membrane.msh has " + std::to_string(expectedNodes) + ": written for another mesh?");
    MembraneState s;
    for (std::size_t i = 0; i < reader.count(); ++i) {
        const auto& r = reader.row(6);
        s.position.push_back({r[0], r[1], r[2]});
        s.velocity.push_back({r[3], r[4], r[5]});
    }
    reader.requireEnd();
    return s;
}

} // namespace softgrain::io

#include "coupling/DemStateFile.hpp"

#include <limits>

#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/FileText.hpp"
#include "coupling/BinaryStream.hpp"

namespace softgrain::coupling {
namespace {

constexpr char magic[] = "softgrain dem.state 1\n";

void vec3(Writer& w, const dem::Vec3& v) { w.number(v.x); w.number(v.y); w.number(v.z); }
dem::Vec3 vec3(Reader& r) { const double x = r.number(), y = r.number(), z = r.number(); return {x, y, z}; }

void ints(Writer& w, const std::vector<int>& v)
{
    w.count(v.size());
    for (int i : v) w.number(static_cast<double>(i));
}
constexpr long long intMax = std::numeric_limits<int>::max();

std::vector<int> ints(Reader& r, const char* what)
{
    std::vector<int> v(r.count());
    for (int& i : v) i = static_cast<int>(r.integer(what, 0, intMax));
    return v;
}

// The particle arrays, in one fixed order.
template <class P> auto arraysOf(P& p)
{
    return std::array{&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz, &p.tx, &p.ty, &p.tz, &p.radius, &p.mass, &p.inertia};
}

} // namespace

void writeDemState(const std::filesystem::path& file, const dem::DemState& s)
{
    Writer w;
    w.raw(magic, sizeof magic - 1);
    w.number(s.time);
    for (const auto* a : arraysOf(s.particles)) w.array(*a);
    ints(w, s.particles.material);
    ints(w, s.particles.chamber);
    w.count(s.pairSprings.size());
    for (const auto& p : s.pairSprings) {
        w.number(p.first);
        w.number(p.second);
        vec3(w, p.shear);
    }
    w.count(s.planeShear.size());
    for (const auto& plane : s.planeShear) {
        w.count(plane.size());
        for (const auto& v : plane) vec3(w, v);
    }
    w.count(s.planeTouching.size());
    for (auto bits : s.planeTouching) w.number(bits);
    w.count(s.wallContacts.size());
    for (const auto& wall : s.wallContacts) {
        w.count(wall.size());
        for (const auto& contacts : wall) {
            w.count(contacts.size());
            for (const auto& c : contacts) {
                w.number(static_cast<double>(c.feature.kind));
                w.number(c.feature.id);
                w.number(c.triangle);
                for (double weight : c.weight) w.number(weight);
                vec3(w, c.point);
                vec3(w, c.normal);
                w.number(c.overlap);
                vec3(w, c.shear);
                vec3(w, c.force);
            }
        }
    }
    core::writeFileAtomically(file, w.bytes());
}

dem::DemState readDemState(const std::filesystem::path& file)
{
    const std::optional<std::string> bytes = core::readFileText(file);
    if (!bytes) throw core::InputError({file.string(), 0}, "", "cannot open the particles' restart state");
    return parseDemState(*bytes, file.string());
}

dem::DemState parseDemState(const std::string& bytes, const std::string& file)
{
    if (bytes.compare(0, sizeof magic - 1, magic) != 0) throw core::InputError({file, 0}, "", "not a softgrain dem.state file of version 1");
    Reader r(bytes.substr(sizeof magic - 1), file);
    dem::DemState s;
    s.time = r.number();
    for (auto* a : arraysOf(s.particles)) *a = r.array();
    s.particles.material = ints(r, "a material index");
    s.particles.chamber = ints(r, "a chamber index");
    const std::size_t n = s.particles.x.size();
    for (const auto* a : arraysOf(s.particles))
        if (a->size() != n) throw r.error("particle arrays of different lengths");
    if (s.particles.material.size() != n || s.particles.chamber.size() != n) throw r.error("particle arrays of different lengths");
    s.pairSprings.resize(r.count(5 * sizeof(double)));
    for (auto& p : s.pairSprings) {
        p.first = static_cast<std::int32_t>(r.integer("a spring's first particle", 0, intMax));
        p.second = static_cast<std::int32_t>(r.integer("a spring's second particle", 0, intMax));
        p.shear = vec3(r);
        if (static_cast<std::size_t>(p.second) >= n || p.first >= p.second) throw r.error("a spring between particles that do not exist");
    }
    s.planeShear.resize(r.count());
    for (auto& plane : s.planeShear) {
        plane.resize(r.count(3 * sizeof(double)));
        for (auto& v : plane) v = vec3(r);
    }
    s.planeTouching.resize(r.count());
    for (auto& bits : s.planeTouching) bits = static_cast<std::uint32_t>(r.integer("a plane contact flag", 0, std::numeric_limits<std::uint32_t>::max()));
    s.wallContacts.resize(r.count());
    for (auto& wall : s.wallContacts) {
        wall.resize(r.count());
        if (wall.size() != n) throw r.error("wall contacts for another particle count");
        for (auto& contacts : wall) {
            contacts.resize(r.count(19 * sizeof(double)));
            for (auto& c : contacts) {
                c.feature.kind = static_cast<dem::WallFeature::Kind>(r.integer("a wall feature's kind", 0, 2));
                c.feature.id = static_cast<int>(r.integer("a wall feature", -1, intMax));
                c.triangle = static_cast<int>(r.integer("a wall contact's triangle", -1, intMax));
                for (double& weight : c.weight) weight = r.number();
                c.point = vec3(r);
                c.normal = vec3(r);
                c.overlap = r.number();
                c.shear = vec3(r);
                c.force = vec3(r);
            }
        }
    }
    r.requireEnd();
    return s;
}

} // namespace softgrain::coupling

#include "coupling/ObjectStateFile.hpp"

#include "core/AtomicFile.hpp"
#include "core/FileText.hpp"
#include "core/InputError.hpp"
#include "coupling/BinaryStream.hpp"

namespace softgrain::coupling {
namespace {
constexpr char magic[] = "softgrain object.state 1\n";
} // namespace

void writeObjectState(const std::filesystem::path& file, const ObjectState& s)
{
    Writer w;
    w.raw(magic, sizeof magic - 1);
    w.matrix(s.body.centre);
    w.matrix(s.body.rotation);
    w.matrix(s.body.velocity);
    w.matrix(s.body.angularVelocity);
    w.count(s.springs.size());
    for (const auto& spring : s.springs) w.matrix(spring);
    core::writeFileAtomically(file, w.bytes());
}

ObjectState readObjectState(const std::filesystem::path& file)
{
    const auto bytes = core::readFileText(file);
    if (!bytes) throw core::InputError({file.string(), 0}, "", "cannot read the object's restart state (the time directory was written without an object?)");
    if (bytes->compare(0, sizeof magic - 1, magic) != 0) throw core::InputError({file.string(), 0}, "", "not a softgrain object.state file (version 1)");
    Reader r(bytes->substr(sizeof magic - 1), file.string());
    ObjectState s;
    r.matrix(s.body.centre);
    r.matrix(s.body.rotation);
    r.matrix(s.body.velocity);
    r.matrix(s.body.angularVelocity);
    s.springs.resize(r.count(3 * sizeof(double)));
    for (auto& spring : s.springs) r.matrix(spring);
    r.requireEnd();
    return s;
}

} // namespace softgrain::coupling

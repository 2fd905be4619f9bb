#pragma once
// The files of a time directory (docs/formats.md). Text, full precision (17 significant digits,
// so that a restart is bitwise), each written atomically; each reader checks every line and
// throws core::InputError naming the file and line.
//
//   <time>/particles   one particle per line: chamber material radius mass x y z vx vy vz wx wy wz
//   <time>/membrane    one membrane node per line, in constant/membrane.msh's order: x y z vx vy vz
#include <filesystem>
#include <istream>
#include <span>
#include <string>
#include <vector>

#include "dem/ParticleData.hpp"
#include "mesh/HexMesh.hpp"

namespace softgrain::io {

void writeParticles(const std::filesystem::path& file, const dem::ParticleData& particles);
// Materials are checked against the table's size; radii and masses must be positive.
dem::ParticleData readParticles(const std::filesystem::path& file, std::size_t materialCount);
// The same from a stream; `name` stands for the file in the messages (the fuzzer feeds bytes).
dem::ParticleData readParticles(std::istream& in, const std::string& name, std::size_t materialCount);

struct MembraneState {
    mesh::NodeCoordinates position, velocity;
};
void writeMembrane(const std::filesystem::path& file, const MembraneState& state);
// expectedNodes: the mesh's node count (a file for another mesh is an error).
MembraneState readMembrane(const std::filesystem::path& file, std::size_t expectedNodes);
MembraneState readMembrane(std::istream& in, const std::string& name, std::size_t expectedNodes);

} // namespace softgrain::io

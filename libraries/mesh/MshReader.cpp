#include "mesh/MshReader.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/InputError.hpp"
#include "mesh/MeshChecks.hpp"

namespace softgrain::mesh {
namespace {

using core::InputError;

// Reads whitespace-separated items line by line, so that every error can name its line.
class LineReader {
public:
    LineReader(std::istream& in, std::string file) : file_(std::move(file)), in_(in) {}

    bool nextLine()
    {
        while (std::getline(in_, text_)) {
            ++line_;
            if (!text_.empty() && text_.back() == '\r') text_.pop_back();
            if (text_.find_first_not_of(" \t") != std::string::npos) {
                items_.clear();
                items_.str(text_);
                return true;
            }
        }
        return false;
    }
    void requireLine(const std::string& what)
    {
        if (!nextLine()) throw InputError({file_, line_}, "", "unexpected end of file (truncated?) while reading " + what);
    }
    template <class T> T read(const std::string& what)
    {
        T value{};
        if (!(items_ >> value)) {
            // A short last line is what a cut-off file looks like: say so.
            const bool lastLine = in_.eof() || in_.peek() == std::char_traits<char>::eof();
            throw error("expected " + what + " in '" + text_ + "'" + (lastLine ? ": the file ends on this line (truncated?)" : ""));
        }
        return value;
    }
    std::string readQuoted()
    {
        std::string word;
        items_ >> std::ws;
        if (items_.peek() != '"') return read<std::string>("a name");
        items_.get();
        std::getline(items_, word, '"');
        return word;
    }
    const std::string& text() const { return text_; }
    InputError error(const std::string& message) const { return InputError({file_, line_}, "", message); }

private:
    std::string file_;
    std::istream& in_;
    std::string text_;
    std::istringstream items_;
    int line_ = 0;
};

struct Entities {
    // (dim, entity tag) -> physical tags
    std::map<std::pair<int, int>, std::vector<int>> physicals;
};

void readEntities(LineReader& r, Entities& entities)
{
    r.requireLine("$Entities counts");
    int counts[4];
    for (int& c : counts) c = r.read<int>("an entity count");
    for (int dim = 0; dim < 4; ++dim)
        for (int i = 0; i < counts[dim]; ++i) {
            r.requireLine("an entity");
            const int tag = r.read<int>("an entity tag");
            const int coordinates = dim == 0 ? 3 : 6;
            for (int k = 0; k < coordinates; ++k) r.read<double>("a bounding-box coordinate");
            const int numPhysicals = r.read<int>("a physical-tag count");
            auto& tags = entities.physicals[{dim, tag}];
            for (int k = 0; k < numPhysicals; ++k) tags.push_back(r.read<int>("a physical tag"));
        }
    r.requireLine("$EndEntities");
    if (r.text() != "$EndEntities") throw r.error("expected $EndEntities, found '" + r.text() + "'");
}

} // namespace

HexMesh readMsh(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) throw InputError({file.string(), 0}, "", "cannot open mesh file (run gripperMesh first?)");
    return readMsh(in, file.string());
}

HexMesh readMsh(std::istream& in, const std::string& name)
{
    LineReader r(in, name);
    std::map<std::pair<int, int>, std::string> physicalNames;   // (dim, tag) -> name
    Entities entities;
    std::unordered_map<std::size_t, std::int32_t> nodeIndex;    // gmsh node tag -> our index
    HexMesh mesh;
    std::vector<std::pair<std::vector<int>, std::array<std::size_t, 4>>> quads;   // physical tags, node tags
    std::vector<std::array<std::size_t, 8>> hexTags;
    bool sawFormat = false, sawNodes = false, sawElements = false;

    while (r.nextLine()) {
        const std::string section = r.text();
        if (section == "$MeshFormat") {
            r.requireLine("the mesh format");
            const double version = r.read<double>("a format version");
            const int binary = r.read<int>("the file type (0 for ASCII)");
            if (version < 4.1 || version >= 5.0) throw r.error("mesh format " + std::to_string(version) + " is not supported; expected 4.1 (gmsh's Mesh.MshFileVersion = 4.1)");
            if (binary != 0) throw r.error("binary .msh files are not supported; write ASCII (Mesh.Binary = 0)");
            sawFormat = true;
            r.requireLine("$EndMeshFormat");
        } else if (section == "$PhysicalNames") {
            r.requireLine("the physical-name count");
            const int n = r.read<int>("a count");
            for (int i = 0; i < n; ++i) {
                r.requireLine("a physical name");
                const int dim = r.read<int>("a dimension");
                const int tag = r.read<int>("a physical tag");
                physicalNames[{dim, tag}] = r.readQuoted();
            }
            r.requireLine("$EndPhysicalNames");
        } else if (section == "$Entities") {
            readEntities(r, entities);
        } else if (section == "$Nodes") {
            r.requireLine("the node counts");
            const auto blocks = r.read<std::size_t>("a block count");
            const auto total = r.read<std::size_t>("a node count");
            // Counts from the file are not trusted for allocation: a corrupt header must give an
            // error at its line, not an allocation failure.
            const std::size_t reserve = std::min<std::size_t>(total, 1u << 22);
            mesh.nodes.x.reserve(reserve); mesh.nodes.y.reserve(reserve); mesh.nodes.z.reserve(reserve);
            for (std::size_t b = 0; b < blocks; ++b) {
                r.requireLine("a node block header");
                r.read<int>("an entity dimension");
                r.read<int>("an entity tag");
                if (r.read<int>("the parametric flag") != 0) throw r.error("parametric node coordinates are not supported");
                const auto count = r.read<std::size_t>("a node count");
                std::vector<std::size_t> tags;
                for (std::size_t k = 0; k < count; ++k) {
                    r.requireLine("a node tag");
                    tags.push_back(r.read<std::size_t>("a node tag"));
                }
                for (const auto t : tags) {
                    r.requireLine("node coordinates");
                    const double x = r.read<double>("x"), y = r.read<double>("y"), z = r.read<double>("z");
                    nodeIndex[t] = static_cast<std::int32_t>(mesh.nodes.size());
                    mesh.nodes.push_back({x, y, z});
                }
            }
            if (mesh.nodes.size() != total) throw r.error("node count " + std::to_string(mesh.nodes.size()) + " differs from the header's " + std::to_string(total));
            r.requireLine("$EndNodes");
            sawNodes = true;
        } else if (section == "$Elements") {
            r.requireLine("the element counts");
            const auto blocks = r.read<std::size_t>("a block count");
            r.read<std::size_t>("an element count");
            for (std::size_t b = 0; b < blocks; ++b) {
                r.requireLine("an element block header");
                const int dim = r.read<int>("an entity dimension");
                const int tag = r.read<int>("an entity tag");
                const int type = r.read<int>("an element type");
                const auto count = r.read<std::size_t>("an element count");
                const auto& physicals = entities.physicals[{dim, tag}];
                for (std::size_t e = 0; e < count; ++e) {
                    r.requireLine("an element");
                    r.read<std::size_t>("an element tag");
                    if (type == 5) {
                        std::array<std::size_t, 8> n{};
                        for (auto& t : n) t = r.read<std::size_t>("a node tag of a hexahedron");
                        hexTags.push_back(n);
                    } else if (type == 3) {
                        std::array<std::size_t, 4> n{};
                        for (auto& t : n) t = r.read<std::size_t>("a node tag of a quadrilateral");
                        quads.push_back({physicals, n});
                    } else if (dim == 3 || dim == 2) {
                        throw r.error("element type " + std::to_string(type) + " is not supported: the membrane must be all 8-node hexahedra (type 5) with 4-node quadrilateral faces (type 3)");
                    }
                }
            }
            r.requireLine("$EndElements");
            sawElements = true;
        }
    }
    if (!sawFormat) throw InputError({name, 0}, "", "no $MeshFormat section: not a gmsh .msh file");
    if (!sawNodes || !sawElements) throw InputError({name, 0}, "", "no $Nodes or $Elements section (truncated file?)");
    if (hexTags.empty()) throw InputError({name, 0}, "", "no hexahedra: the membrane volume is missing");

    const auto index = [&](std::size_t tag) {
        const auto it = nodeIndex.find(tag);
        if (it == nodeIndex.end()) throw InputError({name, 0}, "", "an element refers to node " + std::to_string(tag) + ", which is not in $Nodes");
        return it->second;
    };
    for (const auto& h : hexTags) {
        Hex hex;
        for (int k = 0; k < 8; ++k) hex[k] = index(h[k]);
        mesh.hexes.push_back(hex);
    }
    for (const auto& [physicals, n] : quads)
        for (int p : physicals) {
            const auto it = physicalNames.find({2, p});
            const std::string group = it != physicalNames.end() ? it->second : "surface" + std::to_string(p);
            auto& fg = mesh.faceGroups[group];
            fg.name = group;
            fg.faces.push_back({index(n[0]), index(n[1]), index(n[2]), index(n[3])});
        }
    try {
        orientMesh(mesh);
    } catch (const std::runtime_error& e) {
        throw InputError({name, 0}, "", e.what());
    }
    return mesh;
}

void requireFaceGroups(const HexMesh& mesh, const std::filesystem::path& file, const std::vector<std::string>& names)
{
    for (const auto& wanted : names)
        if (!mesh.faceGroups.count(wanted)) {
            std::string present;
            for (const auto& [n, g] : mesh.faceGroups) present += (present.empty() ? "" : ", ") + n;
            throw core::InputError({file.string(), 0}, "", "the mesh has no physical group '" + wanted + "' (it has: " + (present.empty() ? "none" : present) + "); make it with gripperMesh");
        }
}

} // namespace softgrain::mesh

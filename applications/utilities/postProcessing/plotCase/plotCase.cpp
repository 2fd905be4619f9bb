// plotCase: PNG plots of a case's post-processing results, made headless with gnuplot.
//
// Description
//     Reads the tables of tipDisplacement and chamberVolume for one start time (default: the
//     earliest under postProcessing/tipDisplacement/) and writes, under
//     postProcessing/plotCase/<startTime>/:
//       tipTrajectory.png   the tip centre's path, delta_z against delta_x, mm
//       bendingAngle.png    phi_board and phi_max against time, deg: over the whole run from
//                           demFemSolver's tipHistory.dat when there is one, and at the write
//                           times from tipDisplacement
//       fingerShape.png     the axis (x, z) at the last time beside the reference, mm
//       volumeRatio.png     J per chamber against time (when chamberVolume has run)
//       fingerImage.png     side view (x-z) of the deformed membrane at the case's latest time
//                           with a membrane file: its side-wall grid, the cavity outlines and the
//                           particles of that time as circles coloured by chamber
//       plots.gp            the gnuplot script that made them (edit and rerun: gnuplot plots.gp)
//     Uses gnuplot's `png` terminal (libgd), which Debian's gnuplot-nox has; each PNG is written
//     under a temporary name and renamed into place. Existing plots are kept unless -overwrite.
//
// Usage
//     plotCase [-case DIR] [-startTime NAME] [-gnuplot PATH] [-overwrite]
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/Application.hpp"
#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/InputError.hpp"
#include "io/StateFiles.hpp"
#include "mesh/MshReader.hpp"
#include "postProcessing/ResultTable.hpp"
#include "postProcessing/SideView.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;
namespace fs = std::filesystem;

namespace {

// The earliest start time (by value) that tipDisplacement wrote.
std::string earliestStartTime(const fs::path& utilityDirectory)
{
    std::optional<std::pair<double, std::string>> best;
    if (fs::is_directory(utilityDirectory))
        for (const auto& entry : fs::directory_iterator(utilityDirectory)) {
            const std::string name = entry.path().filename().string();
            char* end = nullptr;
            const double value = std::strtod(name.c_str(), &end);
            if (!entry.is_directory() || end == name.c_str() || *end != '\0') continue;
            if (!best || value < best->first) best = {value, name};
        }
    if (!best) throw core::InputError({utilityDirectory.string(), 0}, "", "no results to plot: run tipDisplacement first");
    return best->second;
}

// Text built piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
std::string join(std::initializer_list<std::string_view> parts)
{
    std::string text;
    for (const auto part : parts) text.append(part);
    return text;
}

// gnuplot's column expression for a named column, as `(scale*$n)`.
std::string column(const ParsedTable& table, const fs::path& file, const std::string& name, double scale = 1.0)
{
    return join({"(", formatNumber(scale), "*$", std::to_string(table.column(name, file) + 1), ")"});
}

std::string singleQuoted(const fs::path& p) { return join({"'", p.string(), "'"}); }

// The case's latest time directory that holds a membrane file, if any.
std::optional<core::TimeDirectory> latestMembraneTime(const core::Case& theCase)
{
    const auto times = theCase.times();
    for (auto t = times.rbegin(); t != times.rend(); ++t)
        if (fs::exists(theCase.time(t->name) / "membrane")) return *t;
    return std::nullopt;
}

// Writes the side-view data files and returns the gnuplot lines of the finger image.
std::string fingerImage(const core::Case& theCase, const core::TimeDirectory& time, const fs::path& directory, const fs::path& output)
{
    const auto meshFile = theCase.constant("membrane.msh");
    const auto mesh = mesh::readMsh(meshFile);
    const auto state = io::readMembrane(theCase.time(time.name) / "membrane", mesh.nodes.size());
    std::string plot = join({"set output ", singleQuoted(output), "\nset title 'Finger at time ", time.name,
                             " (side view, looking along +y)'\nset xlabel 'x [mm]'\nset ylabel 'z [mm]'\nset size ratio -1\n",
                             "set key bottom left box opaque\nset style fill transparent solid 0.5 noborder\nplot "});
    const auto outer = directory / "fingerImage.outer", chambers = directory / "fingerImage.chambers";
    core::writeFileAtomically(outer, sideViewEdges(mesh, state.position, "outer"));
    std::string cavityEdges;
    for (const char* group : {"chamber1", "chamber2"}) cavityEdges += sideViewEdges(mesh, state.position, group);
    core::writeFileAtomically(chambers, cavityEdges);
    // Particles first, so that the membrane's lines stay visible on top of them.
    const auto particleFile = theCase.time(time.name) / "particles";
    if (fs::exists(particleFile)) {
        const auto particles = io::readParticles(particleFile, std::numeric_limits<std::size_t>::max());
        const auto data = directory / "fingerImage.particles";
        core::writeFileAtomically(data, sideViewParticles(particles));
        for (const auto& [chamber, colour] : {std::pair{1, "royalblue"}, std::pair{2, "orange-red"}, std::pair{0, "dark-green"}}) {
            if (std::find(particles.chamber.begin(), particles.chamber.end(), chamber) == particles.chamber.end()) continue;
            plot += join({singleQuoted(data), " using (1e3*$1):($4==", std::to_string(chamber), " ? 1e3*$2 : 1/0):(1e3*$3) with circles lc rgb '",
                          colour, "' title 'particles, chamber ", std::to_string(chamber), "', "});
        }
        std::printf("Finger image: time %s, %zu particles\n", time.name.c_str(), particles.size());
    }
    plot += join({singleQuoted(outer), " using (1e3*$1):(1e3*$2) with lines lc rgb 'gray60' title 'membrane', ", singleQuoted(chambers),
                  " using (1e3*$1):(1e3*$2) with lines lw 0.5 lc rgb 'gray25' title 'cavity walls'"});
    return join({plot, "\nset size noratio\n"});
}

// The x and z ranges (mm) of the finger-shape plot: every point of the deformed and the reference
// axis inside, at true aspect ratio in a frame no narrower than 3/4 of its height, so that a
// straight finger is not a line in an empty frame and the bend shows; and a tick step giving
// about five labelled ticks along x.
std::string shapeWindow(const ParsedTable& axis, const fs::path& axisFile)
{
    const auto x = axis.column("x", axisFile), z = axis.column("z", axisFile), ux = axis.column("ux", axisFile), z0 = axis.column("z0", axisFile);
    double xLow = 1e300, xHigh = -1e300, zLow = 1e300, zHigh = -1e300;
    for (const auto& row : axis.rows)
        for (const auto& [px, pz] : {std::pair{row[x], row[z]}, std::pair{row[x] - row[ux], row[z0]}}) {
            xLow = std::min(xLow, 1e3 * px), xHigh = std::max(xHigh, 1e3 * px);
            zLow = std::min(zLow, 1e3 * pz), zHigh = std::max(zHigh, 1e3 * pz);
        }
    if (axis.rows.empty()) return "";
    const double height = 1.1 * (zHigh - zLow) + 1.0, width = std::max(1.1 * (xHigh - xLow) + 1.0, 0.75 * height);
    const double xMid = 0.5 * (xLow + xHigh), zMid = 0.5 * (zLow + zHigh);
    double step = 1;
    for (const double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0})
        if (width / candidate <= 6) { step = candidate; break; }
    char text[256];
    std::snprintf(text, sizeof text, "set xrange [%.6g:%.6g]\nset yrange [%.6g:%.6g]\nset xtics %g\n", xMid - 0.5 * width, xMid + 0.5 * width,
                  zMid - 0.5 * height, zMid + 0.5 * height, step);
    return text;
}

} // namespace

int main(int argc, char* argv[])
{
    const core::AppInfo info{"plotCase", "PNG plots (gnuplot, headless): tip trajectory, bending angle, finger shape, volume ratio, side view with particles.",
                             {{"startTime", "NAME", "which postProcessing/<utility>/<startTime> results to plot (default: the earliest)"},
                              {"gnuplot", "PATH", "the gnuplot executable (default: gnuplot on PATH)"},
                              {"overwrite", "", "replace existing plots"}},
                             false};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto results = theCase.root() / "postProcessing";
        const std::string startTime = args.found("startTime") ? args.get("startTime") : earliestStartTime(results / "tipDisplacement");
        const auto tipFile = results / "tipDisplacement" / startTime / "tipDisplacement.dat";
        const auto axisFile = results / "tipDisplacement" / startTime / "axis.dat";
        const auto volumeFile = results / "chamberVolume" / startTime / "chamberVolume.dat";
        const auto tip = readTable(tipFile);
        const auto axis = readTable(axisFile);
        const bool haveVolumes = fs::exists(volumeFile);

        std::vector<std::string> pictures{"tipTrajectory.png", "bendingAngle.png", "fingerShape.png"};
        if (haveVolumes) pictures.push_back("volumeRatio.png");
        else std::printf("No %s: skipping the volume ratio plot (run chamberVolume)\n", volumeFile.string().c_str());
        const auto imageTime = latestMembraneTime(theCase);
        if (imageTime) pictures.push_back("fingerImage.png");
        else std::printf("No time directory with a membrane file: skipping the finger image\n");
        const auto directory = resultDirectory(theCase, "plotCase", startTime, pictures, args.found("overwrite"));
        fs::create_directories(directory);
        const auto temporary = [&](const std::string& name) { return directory / join({".", name, ".tmp"}); };

        // 1. The gnuplot script, columns looked up by name in each table's header.
        std::string script = join({"# Written by plotCase for ", theCase.root().string(), ", start time ", startTime, "\n",
                                   "set terminal png size 900,650 noenhanced\nset grid\nset key top left\n"});
        script += join({"set output ", singleQuoted(temporary("tipTrajectory.png")), "\nset title 'Tip trajectory (tip face centre)'\n",
                        "set xlabel 'delta_x [mm]'\nset ylabel 'delta_z [mm]'\nset size ratio -1\n", "plot ", singleQuoted(tipFile), " using ",
                        column(tip, tipFile, "delta_x", 1e3), ":", column(tip, tipFile, "delta_z", 1e3),
                        " with linespoints pt 7 title 'tip path'\nset size noratio\n"});
        // The bending angle over the whole run from the solver's own record (every few steps) when
        // the case has one, with the write times' values as points.
        const auto historyFile = results / "demFemSolver" / startTime / "tipHistory.dat";
        std::string history;
        if (fs::exists(historyFile)) {
            const auto h = readTable(historyFile);
            history = join({singleQuoted(historyFile), " using ", column(h, historyFile, "time"), ":", column(h, historyFile, "phi_board"),
                            " with lines lw 2 lc rgb 'royalblue' title 'phi_board, over the run (demFemSolver)', ", singleQuoted(historyFile), " using ",
                            column(h, historyFile, "time"), ":", column(h, historyFile, "phi_max"),
                            " with lines lw 1 lc rgb 'gray50' title 'phi_max, over the run', "});
        } else {
            std::printf("No %s: the bending angle at the write times only\n", historyFile.string().c_str());
        }
        script += join({"set output ", singleQuoted(temporary("bendingAngle.png")), "\nset title 'Bending angle'\n",
                        "set xlabel 'time [s]'\nset ylabel 'phi [deg]'\n", "plot ", history, singleQuoted(tipFile), " using ", column(tip, tipFile, "time"), ":",
                        column(tip, tipFile, "phi_board"), " with points pt 7 ps 1.5 lc rgb 'black' title 'phi_board at the write times', '' using ",
                        column(tip, tipFile, "time"), ":", column(tip, tipFile, "phi_max"), " with points pt 6 lc rgb 'gray30' title 'phi_max at the write times'\n"});
        // The reference axis point is the current one minus its displacement: x - ux against z0.
        const std::string referenceX = join({"(1e3*($", std::to_string(axis.column("x", axisFile) + 1), "-$",
                                             std::to_string(axis.column("ux", axisFile) + 1), "))"});
        script += join({"set output ", singleQuoted(temporary("fingerShape.png")), "\nset title 'Finger axis at the last time (true aspect ratio)'\n",
                        "set xlabel 'x [mm]'\nset ylabel 'z [mm]'\nset size ratio -1\nset key bottom right box opaque\n", shapeWindow(axis, axisFile),
                        "plot ", singleQuoted(axisFile), " using ", referenceX, ":", column(axis, axisFile, "z0", 1e3),
                        " with lines lw 3 dt 2 lc rgb 'black' title 'reference axis (before actuation)', '' using ",
                        column(axis, axisFile, "x", 1e3), ":", column(axis, axisFile, "z", 1e3),
                        " with linespoints lw 2 pt 7 ps 0.6 lc rgb 'royalblue' title 'deformed axis'\n",
                        "set size noratio\nset autoscale x\nset autoscale y\nset xtics autofreq\nset key top left nobox noopaque\n"});
        if (haveVolumes) {
            const auto volumes = readTable(volumeFile);
            script += join({"set output ", singleQuoted(temporary("volumeRatio.png")), "\nset title 'Chamber volume ratio J = V_initial / V'\n",
                            "set xlabel 'time [s]'\nset ylabel 'J [-]'\nplot "});
            std::string separator;
            for (const auto& c : volumes.columns) {
                if (c.name.empty() || c.name[0] != 'J') continue;
                script += join({separator, singleQuoted(volumeFile), " using ", column(volumes, volumeFile, "time"), ":", column(volumes, volumeFile, c.name),
                                " with linespoints pt 7 title '", c.name, "'"});
                separator = ", ";
            }
            script += "\n";
        }
        if (imageTime) script += fingerImage(theCase, *imageTime, directory, temporary("fingerImage.png"));
        script += "unset output\n";
        const auto scriptFile = directory / "plots.gp";
        core::writeFileAtomically(scriptFile, script);

        // 2. Run gnuplot, then move each finished picture into place.
        const std::string gnuplot = args.getOrDefault("gnuplot", "gnuplot");
        const std::string command = join({singleQuoted(fs::path(gnuplot)), " ", singleQuoted(scriptFile), " 2> ", singleQuoted(directory / "log.gnuplot")});
        if (std::system(command.c_str()) != 0)
            throw std::runtime_error(join({"gnuplot failed (see ", (directory / "log.gnuplot").string(),
                                           "); is it installed? Debian: apt-get install gnuplot-nox"}));
        for (const auto& name : pictures) {
            if (!fs::exists(temporary(name)) || fs::file_size(temporary(name)) == 0) throw std::runtime_error(join({"gnuplot wrote no ", name}));
            fs::rename(temporary(name), directory / name);
            std::printf("Wrote %s\n", (directory / name).string().c_str());
        }
        return 0;
    });
}

// benderTheory: the analytical two-layer bender (paper's Eqs. 1-5) for the case's finger.
//
// Description
//     The fast first estimate before a coupled run. The two chambers are the two layers of a
//     Timoshenko bimetal strip: thicknesses h1, h2 (default the chamber widths a1, a2), depth b
//     and length L from system/gripperMeshDict; moduli and the mismatch strain from
//     system/benderTheoryDict:
//         E1              <Pa>;   // effective axial modulus of layer 1 (chamber 1 and its filling)
//         E2              <Pa>;
//         mismatchStrain  <->;    // eps1 - eps2 at full actuation; > 0 bends towards +x
//         h1 <m>; h2 <m>;         // optional: layer thicknesses (default a1, a2)
//         steps <int>;            // optional: rows for tau = 0, 1/steps, ..., 1 (default 10)
//     The mismatch ramps linearly with the normalised actuation time tau (model.md). For each
//     tau: curvature (Eq. 1), phi_max = 180 L/(pi rho) (Eq. 5), the constant-curvature arc tip
//     (exact for a uniform mismatch), Timoshenko's layer force F (our reading of Eq. 2) and the
//     perpendicular tip-load elastica with F (Eqs. 3-4, Bisshopp & Drucker). See
//     docs/postProcessing.md. Writes postProcessing/benderTheory/0/benderTheory.dat (start time 0:
//     the model has no time directories) and prints the full-actuation values.
//
// Usage
//     benderTheory [-case DIR] [-overwrite]
#include <array>
#include <cstdio>

#include "core/Application.hpp"
#include "core/Dictionary.hpp"
#include "mesh/GripperGeometry.hpp"
#include "postProcessing/BenderTheory.hpp"
#include "postProcessing/ResultTable.hpp"

using namespace softgrain;
using namespace softgrain::postProcessing;

int main(int argc, char* argv[])
{
    const core::AppInfo info{"benderTheory",
                             "Analytical two-layer bender (Timoshenko curvature, arc, elastica) from system/gripperMeshDict and system/benderTheoryDict.",
                             {{"overwrite", "", "replace an existing postProcessing/benderTheory/0/ result"}},
                             false};
    return core::runApplication(argc, argv, info, [](const core::ArgList& args) {
        const core::Case theCase(args.casePath());
        const auto meshDict = core::Dictionary::readFile(theCase.system("gripperMeshDict"));
        const auto geometry = mesh::GripperGeometry::read(meshDict);
        meshDict.checkAllRead();
        if (geometry.variant != mesh::ChamberVariant::dualChamber)
            throw meshDict.error("variant", "benderTheory models a dual-chamber finger (two layers); this case is " + toString(geometry.variant));

        const auto dict = core::Dictionary::readFile(theCase.system("benderTheoryDict"));
        BenderLayers layers;
        layers.E1 = dict.getPositive("E1");
        layers.E2 = dict.getPositive("E2");
        const double mismatch = dict.get<double>("mismatchStrain");
        layers.h1 = dict.getPositiveOrDefault("h1", geometry.a1);
        layers.h2 = dict.getPositiveOrDefault("h2", geometry.a2);
        const int steps = dict.getOrDefault<int>("steps", 10);
        if (steps < 1) throw dict.error("steps", "must be at least 1");
        dict.checkAllRead();
        layers.depth = geometry.b;
        layers.length = geometry.L;

        const std::array<std::string, 1> files{"benderTheory.dat"};
        const auto directory = resultDirectory(theCase, "benderTheory", "0", files, args.found("overwrite"));
        std::printf("Layers: h1 = %g m, h2 = %g m, E1 = %g Pa, E2 = %g Pa, depth b = %g m, length L = %g m\n", layers.h1, layers.h2,
                    layers.E1, layers.E2, layers.depth, layers.length);
        std::printf("Mismatch strain at full actuation eps1 - eps2 = %g\n\n", mismatch);

        const double stiffness = compositeBendingStiffness(layers);
        ResultTable table({"benderTheory: two-layer bender, paper's Eqs. 1-5 (docs/postProcessing.md)",
                           "mismatch = tau * mismatchStrain; composite EI = " + formatNumber(stiffness) + " N m^2",
                           "arc: constant curvature (exact for a uniform mismatch); elastica: tip load F perpendicular to the initial axis"},
                          {{"tau", "-"}, {"mismatch", "-"}, {"curvature", "1/m"}, {"phi_max", "deg"}, {"delta_x_arc", "m"},
                           {"delta_z_arc", "m"}, {"F", "N"}, {"loadParameter", "-"}, {"phi_elastica", "deg"},
                           {"delta_x_elastica", "m"}, {"delta_z_elastica", "m"}});
        BenderPrediction last;
        for (int i = 0; i <= steps; ++i) {
            const double tau = static_cast<double>(i) / steps;
            last = predictBender(layers, tau * mismatch);
            const std::array<double, 11> row{tau, tau * mismatch, last.curvature, last.phiMax, last.arcDeltaX, last.arcDeltaZ,
                                             last.layerForce, last.loadParameter, last.elasticaTipAngle, last.elasticaDeltaX, last.elasticaDeltaZ};
            table.addRow(row);
        }
        table.write(directory / files[0]);

        std::printf("At full actuation (tau = 1):\n");
        std::printf("curvature = %.9g 1/m\nrho = %.9g m\nphi_max = %.9g deg\ndelta_x_arc = %.9g m\ndelta_z_arc = %.9g m\n", last.curvature,
                    last.curvature != 0 ? 1 / last.curvature : 0.0, last.phiMax, last.arcDeltaX, last.arcDeltaZ);
        std::printf("F = %.9g N\nEI = %.9g N m^2\nloadParameter = %.9g\nphi_elastica = %.9g deg\ndelta_x_elastica = %.9g m\n"
                    "delta_z_elastica = %.9g m\n",
                    last.layerForce, stiffness, last.loadParameter, last.elasticaTipAngle, last.elasticaDeltaX, last.elasticaDeltaZ);
        std::printf("\nWrote %s\n", (directory / files[0]).string().c_str());
        return 0;
    });
}

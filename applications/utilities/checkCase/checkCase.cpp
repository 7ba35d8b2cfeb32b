// checkCase: reads and checks a whole case (constant/fluidProperties, system/sphDict and the
// particles of the start time) as a solver would, and prints what it found; like OpenFOAM's
// checkMesh, it is the quick answer to "will this case run?".

#include "core/Application.hpp"
#include "core/Log.hpp"
#include "core/Time.hpp"
#include "io/FluidProperties.hpp"
#include "io/ParticleFile.hpp"
#include "io/SphDict.hpp"
#include "kernels/Kernels.hpp"

#include <array>
#include <limits>

using namespace sluice;

namespace {

template <int Dim>
void checkParticles(const std::filesystem::path& file, const io::SphDict& sph,
                    const io::FluidProperties& fluid) {
    const auto data = io::readParticleFile<Dim>(file);
    const auto& set = data.particles;
    std::array<std::size_t, 3> count{};
    Eigen::Matrix<double, Dim, 1> lo =
        Eigen::Matrix<double, Dim, 1>::Constant(std::numeric_limits<double>::max());
    Eigen::Matrix<double, Dim, 1> hi = -lo;
    double fluidLow = std::numeric_limits<double>::max();
    double fluidHigh = std::numeric_limits<double>::lowest();
    double maxSpeed = 0.0;
    const double g = fluid.gravity.norm();
    const Eigen::Matrix<double, Dim, 1> up =
        g > 0.0 ? Eigen::Matrix<double, Dim, 1>((-fluid.gravity / g).template head<Dim>())
                : Eigen::Matrix<double, Dim, 1>::Unit(1);
    for (std::size_t i = 0; i < set.size(); ++i) {
        ++count[static_cast<std::size_t>(set.kind[i])];
        lo = lo.cwiseMin(set.position[i]);
        hi = hi.cwiseMax(set.position[i]);
        if (set.kindOf(i) == particles::Kind::fluid) {
            fluidLow = std::min(fluidLow, set.position[i].dot(up));
            fluidHigh = std::max(fluidHigh, set.position[i].dot(up));
            maxSpeed = std::max(maxSpeed, set.velocity[i].norm());
        }
    }
    const double dx =
        sph.particleSpacing ? *sph.particleSpacing : data.particleSpacing.value_or(0.0);
    if (!(dx > 0.0)) {
        throw core::InputError(sph.file, 0, "particleSpacing",
                               "the particles file " + file.string() +
                                   " records no particleSpacing; give particleSpacing here");
    }
    const double h = sph.kernel.smoothingLengthRatio * dx;
    const double support = h * kernels::supportFactor(sph.kernel.type);
    core::info("Particles " + file.string() + " at time " + core::formatNumber(data.time) + ":");
    core::info("  fluid " + std::to_string(count[0]) + ", wall " + std::to_string(count[1]) +
               ", moving wall " + std::to_string(count[2]));
    std::string box = "  bounding box min (";
    for (int k = 0; k < Dim; ++k) {
        box += (k ? ", " : "") + core::formatNumber(lo[k]);
    }
    box += ") max (";
    for (int k = 0; k < Dim; ++k) {
        box += (k ? ", " : "") + core::formatNumber(hi[k]);
    }
    core::info(box + ") m");
    core::info("  particleSpacing " + core::formatNumber(dx) + " m, h " + core::formatNumber(h) +
               " m, kernel " + sph.kernel.type + " with support " + core::formatNumber(support) +
               " m");
    if (fluid.soundSpeed) {
        core::info("  soundSpeed " + core::formatNumber(*fluid.soundSpeed) + " m/s");
    } else if (count[0] > 0) {
        const auto c = io::autoSoundSpeed(fluid, fluidHigh - fluidLow + dx, maxSpeed);
        core::info("  soundSpeed auto: " + core::formatNumber(c.value) + " m/s (" + c.reason + ")");
    }
}

} // namespace

int main(int argc, char** argv) {
    return core::runApplication(
        "checkCase", "Reads and checks constant/fluidProperties, system/sphDict and the particles.",
        argc, argv, [](const core::Arguments& args) {
            const auto sph = io::readSphDict(args.caseDir / "system" / "sphDict");
            const auto fluid = io::readFluidProperties(
                args.caseDir / "constant" / "fluidProperties", sph.dimensions);
            core::info("sphDict: solver " + sph.solver + ", " + std::to_string(sph.dimensions) +
                       "D, endTime " + core::formatNumber(sph.time.endTime) + " s, writeInterval " +
                       core::formatNumber(sph.time.writeInterval) + " s");
            std::filesystem::path file = args.caseDir / "0" / "particles.vtp";
            if (sph.time.startFrom == "latestTime") {
                if (const auto latest = core::latestTime(args.caseDir)) {
                    file = latest->path / "particles.vtp";
                }
            }
            if (sph.dimensions == 2) {
                checkParticles<2>(file, sph, fluid);
            } else {
                checkParticles<3>(file, sph, fluid);
            }
            core::info("The case reads without errors.");
            return 0;
        });
}

// SPDX-License-Identifier: Apache-2.0
// reconstructCase: the time directories a parallel run wrote (particles.pvtp and a piece per
// rank, doc/parallel.md) get a serial particles.vtp of all their particles, for the tools that
// want one file (OpenFOAM's reconstructPar; Sluice itself and ParaView read the pieces as they
// are). The particles are the pieces' one after the other, with every array and field value the
// pieces hold; the pieces stay (-rmPieces removes them), and the .pvd lists particles.vtp.
//
//   reconstructCase                   every time directory that has pieces
//   reconstructCase -latestTime       the newest
//   reconstructCase -time 0.1:0.2     some

#include "core/Application.hpp"
#include "core/Dictionary.hpp"
#include "core/Time.hpp"
#include "io/ParticleFile.hpp"
#include "io/SphDict.hpp"
#include "io/TimeDirectories.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>

using namespace sluice;
namespace fs = std::filesystem;

namespace {

/// Writes <time>/particles.vtp from <time>/particles.pvtp (through a hidden name and a rename,
/// so that it appears whole); returns the particle count.
template <int Dim>
std::size_t reconstruct(const fs::path& timeDir, bool removePieces) {
    const fs::path summary = timeDir / "particles.pvtp";
    const auto file = io::readParticleFile<Dim>(summary);
    const fs::path staging = timeDir / (".particles.vtp.tmp-" + std::to_string(::getpid()));
    io::writeParticleFile<Dim>(staging, file.particles, file.time,
                               file.particleSpacing.value_or(0.0), file.extras);
    fs::rename(staging, timeDir / "particles.vtp");
    if (removePieces) {
        for (int piece = 0; fs::exists(io::pieceFile(summary, piece)); ++piece) {
            fs::remove(io::pieceFile(summary, piece));
        }
        fs::remove(summary);
    }
    return file.particles.size();
}

} // namespace

int main(int argc, char** argv) {
    return core::runApplication(
        "reconstructCase",
        "Writes a serial particles.vtp into each time directory of a parallel run (particles.pvtp "
        "and its pieces).",
        argc, argv,
        [](const core::Arguments& args) {
            const int dim =
                io::readDimensions(core::Dictionary::fromFile(args.caseDir / "system" / "sphDict"));
            const auto times =
                core::selectTimes(core::timeDirectories(args.caseDir),
                                  args.value("-time").value_or(""), args.has("-latestTime"));
            int done = 0;
            for (const auto& t : times) {
                if (!fs::exists(t.path / "particles.pvtp")) {
                    continue;
                }
                const std::size_t n = dim == 2 ? reconstruct<2>(t.path, args.has("-rmPieces"))
                                               : reconstruct<3>(t.path, args.has("-rmPieces"));
                std::cout << "Time = " << t.name << ": " << n << " particles into " << t.name
                          << "/particles.vtp\n";
                ++done;
            }
            if (done == 0) {
                std::cout << "No time directory of a parallel run (particles.pvtp) selected\n";
                return 0;
            }
            io::writePvd(args.caseDir);
            std::cout << "Reconstructed " << done << " time director" << (done == 1 ? "y" : "ies")
                      << "; " << io::pvdPath(args.caseDir).filename().string()
                      << " lists their particles.vtp\n";
            return 0;
        },
        {{"-time", "<ranges>", "the times: 0.1,0.2:0.5,:0.3,0.4: (bounds included; default all)"},
         {"-latestTime", "", "the newest selected time only"},
         {"-rmPieces", "", "remove particles.pvtp and the pieces once particles.vtp is written"}});
}

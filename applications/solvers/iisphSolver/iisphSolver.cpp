// SPDX-License-Identifier: Apache-2.0
// iisphSolver: implicit incompressible SPH on a Sluice case (src/solvers/iisph/IisphSolver.hpp),
// serially or on MPI ranks: mpirun -np N iisphSolver -parallel.

#include "solvers/iisph/IisphSolver.hpp"
#include "solvers/common/runSolver.hpp"

int main(int argc, char** argv) {
    using namespace sluice;
    return solvers::solverMain(
        "iisphSolver",
        "Implicit incompressible SPH: runs the case to time.endTime of system/sphDict.", argc, argv,
        "iisph", iisph::createIisphSolver, true);
}

// SPDX-License-Identifier: Apache-2.0
// wcsphSolver: weakly compressible SPH on a Sluice case (src/solvers/wcsph/WcsphSolver.hpp),
// serially or on MPI ranks: mpirun -np N wcsphSolver -parallel.

#include "solvers/wcsph/WcsphSolver.hpp"
#include "solvers/common/runSolver.hpp"

int main(int argc, char** argv) {
    using namespace sluice;
    return solvers::solverMain(
        "wcsphSolver", "Weakly compressible SPH: runs the case to time.endTime of system/sphDict.",
        argc, argv, "wcsph", wcsph::createWcsphSolver, true);
}

// SPDX-License-Identifier: Apache-2.0
// GoogleTest on MPI ranks: every rank runs every test (the tests are collective); rank 0 prints
// the usual report, the others only their failures, and a failure on any rank makes every rank,
// and so mpirun, exit non-zero.
#include "parallel/Communicator.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace {

class FailurePrinter : public ::testing::EmptyTestEventListener {
public:
    explicit FailurePrinter(int rank)
        : rank_(rank) {}
    void OnTestPartResult(const ::testing::TestPartResult& result) override {
        if (result.failed()) {
            std::printf("rank %d: %s:%d: Failure\n%s\n", rank_,
                        result.file_name() ? result.file_name() : "?", result.line_number(),
                        result.message());
        }
    }

private:
    int rank_;
};

} // namespace

int main(int argc, char** argv) {
    sluice::parallel::MpiSession mpi(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    const sluice::parallel::Communicator comm;
    if (comm.rank() != 0) {
        auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
        delete listeners.Release(listeners.default_result_printer());
        listeners.Append(new FailurePrinter(comm.rank()));
    }
    const int failed = RUN_ALL_TESTS();
    return comm.any(failed != 0) ? 1 : 0;
}

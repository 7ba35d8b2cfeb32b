// SPDX-License-Identifier: Apache-2.0
// runTimeLoop's handling of a step that cannot go on: a step whose advance throws (the neighbour
// search refusing a position that is not finite, a particle far out of the domain) is a blow-up
// like one diagnoseBlowUp finds: the last good state is written, the message names the step, the
// status is 2; and a step that diagnoseBlowUp rejects takes the same path.

#include "solvers/common/RunLoop.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace sluice::solvers;

namespace {

/// A solver with a fixed step that fails in the step from failAt on (by throwing or by a bad
/// state), and records what the loop asked of it.
class FailingSolver final : public StepSolver {
public:
    FailingSolver(double failAt, bool throws)
        : failAt_(failAt)
        , throws_(throws) {}

    double time() const override { return t_; }
    std::size_t particleCount() const override { return 1; }
    std::size_t fluidParticleCount() const override { return 1; }
    double particleSpacing() const override { return 1.0; }
    double smoothingLength() const override { return 1.3; }
    double stableTimeStep() const override { return 0.1; }
    std::vector<TimeStepCriterion> timeStepCriteria() const override {
        return {{"fixed", 0.1, "a test"}};
    }
    void advance(double, double newTime) override {
        if (newTime > failAt_ && throws_) {
            throw std::runtime_error("NeighbourSearch: particle 0 at (nan, 0) m is outside the "
                                     "search grid: its position is not finite");
        }
        t_ = newTime;
        bad_ = newTime > failAt_;
    }
    StepReport report() const override {
        StepReport r;
        r.maxSpeed = 2.0;
        r.meanSpeed = 0.5;
        r.meanDensityError = 0.001;
        r.maxDensityError = 0.004;
        r.extra = "  pressureIterations = 7";
        return r;
    }
    void write(const std::filesystem::path&) const override { ++writes; }
    void keepGoodState() override { goodTime = t_; }
    void writeGoodState(const std::filesystem::path&) const override { writtenGood = goodTime; }
    std::optional<std::string> diagnoseBlowUp() const override {
        return bad_ ? std::optional<std::string>("particle id 0: a value is not finite")
                    : std::nullopt;
    }

    mutable int writes = 0;
    double goodTime = -1.0;
    mutable double writtenGood = -1.0;

private:
    double t_ = 0.0;
    double failAt_;
    bool throws_;
    bool bad_ = false;
};

} // namespace

TEST(RunLoop, AStepThatThrowsIsABlowUpThatWritesTheLastGoodState) {
    for (const bool throws : {true, false}) {
        FailingSolver solver(0.45, throws);
        RunSettings s;
        s.endTime = 1.0;
        s.writeInterval = 10.0; // no regular write before the failure
        s.logInterval = 0;
        std::stringstream log;
        testing::internal::CaptureStderr();
        const int rc = runTimeLoop(solver, s, ".", log);
        const std::string err = testing::internal::GetCapturedStderr();
        EXPECT_EQ(rc, 2) << (throws ? "throwing step" : "bad state");
        EXPECT_NEAR(solver.writtenGood, 0.4, 1e-12); // the state before the failed step
        EXPECT_NE(err.find("blew up in the step from t = 0.4 s"), std::string::npos) << err;
        EXPECT_NE(err.find(throws ? "not finite" : "a value is not finite"), std::string::npos)
            << err;
    }
}

TEST(RunLoop, TheLogHasOpenFoamsLayoutEveryNthStepAndTheLast) {
    FailingSolver solver(10.0, false); // never fails; steps of 0.1 to t = 1 (10 steps)
    RunSettings s;
    s.endTime = 1.0;
    s.writeInterval = 0.25; // write times shorten steps: 0.1 -> 0.25 in two halves, ...
    s.writeTimeDirectories = false;
    s.logInterval = 5;
    std::stringstream log;
    ASSERT_EQ(runTimeLoop(solver, s, ".", log), 0);
    const std::string text = log.str();
    // foamLog's patterns, as a regular expression per line.
    const std::regex time(R"(^Time = (\S+)$)"), deltaT(R"(^deltaT = (\S+)  limitedBy = (\S+)$)"),
        courant(R"(^Courant Number mean: (\S+) max: (\S+)$)"),
        clock(R"(^ExecutionTime = (\S+) s  ClockTime = (\S+) s$)");
    std::vector<double> times, courantMax;
    std::vector<std::string> limits;
    int clocks = 0, iterations = 0;
    std::istringstream in(text);
    std::smatch m;
    for (std::string line; std::getline(in, line);) {
        if (std::regex_match(line, m, time)) {
            times.push_back(std::stod(m[1]));
        } else if (std::regex_match(line, m, deltaT)) {
            limits.push_back(m[2]);
            EXPECT_GT(std::stod(m[1]), 0.0);
        } else if (std::regex_match(line, m, courant)) {
            EXPECT_NEAR(std::stod(m[1]) * 4.0, std::stod(m[2]), 1e-3 * std::stod(m[2]));
            courantMax.push_back(std::stod(m[2]));
        } else if (std::regex_match(line, m, clock)) {
            ++clocks;
            EXPECT_GE(std::stod(m[1]), 0.0);
        } else if (line == "pressureIterations = 7") {
            ++iterations;
        }
    }
    // Steps end at 0.1 0.175 0.25 0.35 0.425 0.5 0.6 0.675 0.75 0.85 0.925 1: the log shows
    // every fifth step and the last.
    const std::vector<double> expected{0.425, 0.85, 1.0};
    ASSERT_EQ(times.size(), expected.size()) << text;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_NEAR(times[i], expected[i], 1e-9) << i;
    }
    ASSERT_EQ(limits.size(), times.size());
    EXPECT_EQ(limits[0], "writeTime"); // 0.35 -> 0.425: half the way to the write time
    EXPECT_EQ(limits[1], "fixed");     // 0.75 -> 0.85: the solver's criterion
    ASSERT_EQ(courantMax.size(), times.size());
    EXPECT_NEAR(courantMax[1], 2.0 * 0.1 / 1.3, 1e-4); // max|v| deltaT / h
    EXPECT_EQ(clocks, static_cast<int>(times.size()));
    EXPECT_EQ(iterations, static_cast<int>(times.size()));
    EXPECT_NE(text.find("End: 12 steps to t = 1 s"), std::string::npos) << text;
}

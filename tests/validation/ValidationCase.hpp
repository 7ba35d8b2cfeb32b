// SPDX-License-Identifier: Apache-2.0
#pragma once
// ValidationCase: a tutorial copied into a scratch directory, its dictionaries edited for the
// test (resolution, end time), its particles generated, and its solver built in-process, so a
// test can look at every step without writing time directories.

#include "core/Dictionary.hpp"
#include "generation/ParticleGenerator.hpp"
#include "io/TimeDirectories.hpp"
#include "solvers/common/CaseSetup.hpp"
#include "solvers/common/RunLoop.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace sluice::validation {

/// A number in full, for a YAML value (std::to_string keeps 6 decimals: 1.25e-5 -> 0.000013).
inline std::string exact(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

namespace fs = std::filesystem;

/// <tmp>/sluice_validation_<name>_<pid>: a directory of this test's own, apart from any other
/// test's that ctest -j runs beside it.
inline fs::path scratchDirectory(const std::string& name) {
    return fs::temp_directory_path() /
           ("sluice_validation_" + name + "_" + std::to_string(::getpid()));
}

class ValidationCase {
public:
    /// Copies tutorials/<tutorial> (system/ and constant/) into a fresh scratch directory.
    ValidationCase(const std::string& tutorial, const std::string& name)
        : dir_(scratchDirectory(name)) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        const fs::path source = fs::path(SLUICE_SOURCE_DIR) / "tutorials" / tutorial;
        fs::copy(source / "system", dir_ / "system", fs::copy_options::recursive);
        fs::copy(source / "constant", dir_ / "constant", fs::copy_options::recursive);
    }
    /// A case from the text of its files ({"system/sphDict", "..."}, ...).
    ValidationCase(const std::string& name, const std::map<std::string, std::string>& files)
        : dir_(scratchDirectory(name)) {
        fs::remove_all(dir_);
        for (const auto& [file, text] : files) {
            fs::create_directories((dir_ / file).parent_path());
            std::ofstream(dir_ / file) << text;
        }
    }
    ~ValidationCase() { fs::remove_all(dir_); }
    ValidationCase(const ValidationCase&) = delete;
    ValidationCase& operator=(const ValidationCase&) = delete;

    const fs::path& dir() const { return dir_; }

    /// Sets `dotted.key` of a dictionary file ("system/sphDict") to a YAML value ("0.5", "[1, 0]").
    void set(const std::string& file, const std::string& key, const std::string& value) {
        YAML::Node root = YAML::LoadFile((dir_ / file).string());
        YAML::Node node = root;
        std::stringstream path(key);
        std::string part;
        std::vector<std::string> parts;
        while (std::getline(path, part, '.')) {
            parts.push_back(part);
        }
        for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
            node.reset(node[parts[i]]);
        }
        node[parts.back()] = YAML::Load(value);
        std::ofstream out(dir_ / file);
        out << root << "\n";
    }

    /// particleGen, in-process.
    template <int Dim>
    void generate() {
        const auto dict = core::Dictionary::fromFile(dir_ / "system" / "particleDict");
        const auto sph = io::readSphDict(dir_ / "system" / "sphDict");
        const auto fluid = io::readFluidProperties(dir_ / "constant" / "fluidProperties", Dim);
        const auto g = generation::generateParticles<Dim>(dict, fluid, sph.equationOfState);
        io::Extras extras;
        extras.regions = generation::regionRanges(g.regions);
        io::writeTimeDirectory<Dim>(dir_, 0.0, g.particles, g.particleSpacing, extras);
    }

    template <int Dim>
    solvers::CaseData<Dim> load(const std::string& solver = "wcsph") const {
        return solvers::loadCase<Dim>(dir_, solvers::readSolverDict(dir_, solver));
    }

private:
    fs::path dir_;
};

/// The rows of <case>/postProcessing/<name>/0/<quantity>.dat (a function object's output): the
/// time, then the values ("nan" where there is none).
inline std::vector<std::vector<double>> readRows(const fs::path& caseDir, const std::string& name,
                                                 const std::string& quantity) {
    std::ifstream in(caseDir / "postProcessing" / name / "0" / (quantity + ".dat"));
    if (!in) {
        throw std::runtime_error("cannot open postProcessing/" + name + "/0/" + quantity + ".dat");
    }
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        std::istringstream words(line);
        std::vector<double> row;
        std::string word;
        while (words >> word) {
            row.push_back(std::stod(word));
        }
        rows.push_back(row);
    }
    return rows;
}

/// Runs a solver to endTime without writing, calling observe(time, writeTime) after each step.
template <class Observer>
int run(solvers::StepSolver& solver, double endTime, double sampleInterval, std::ostream& log,
        Observer&& observe) {
    solvers::RunSettings s;
    s.endTime = endTime;
    s.writeInterval = sampleInterval;
    s.logInterval = 0;
    s.progressInterval = 1e9;
    s.writeTimeDirectories = false;
    s.observer = observe;
    return solvers::runTimeLoop(solver, s, ".", log);
}

} // namespace sluice::validation

// SPDX-License-Identifier: Apache-2.0
#include "Application.hpp"

#include "InputError.hpp"
#include "Version.hpp"

#include <exception>
#include <iostream>

namespace sluice::core {

int runApplication(const std::string& name, const std::string& purpose, int argc, char** argv,
                   const std::function<int(const Arguments&)>& body) {
    Arguments args;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-case" || a == "--case") {
            if (i + 1 >= argc) {
                std::cerr << "Error: " << name << ": " << a
                          << " needs the case directory after it (usage: " << name
                          << " [-case <dir>] [-version] [-help])\n";
                return 1;
            }
            args.caseDir = argv[++i];
        } else if (a == "-help" || a == "--help" || a == "-h") {
            std::cout << "Usage: " << name << " [-case <dir>] [-version] [-help]\n\n"
                      << purpose << "\n\n"
                      << "  -case <dir>  the case directory (default: the working directory)\n"
                      << "  -version     print the version and the git commit, and exit\n"
                      << "  -help        print this, and exit\n";
            return 0;
        } else if (a == "-version" || a == "--version") {
            std::cout << name << " (" << versionLine() << ")\n";
            return 0;
        } else {
            std::cerr << "Error: " << name << ": unknown argument '" << a << "' (usage: " << name
                      << " [-case <dir>] [-version] [-help])\n";
            return 1;
        }
    }
    std::cout << name << " (" << versionLine() << ")  case: "
              << std::filesystem::weakly_canonical(std::filesystem::absolute(args.caseDir)).string()
              << "\n";
    try {
        if (!std::filesystem::is_directory(args.caseDir)) {
            throw InputError(args.caseDir.string(), 0, "", "the case directory does not exist");
        }
        return body(args);
    } catch (const InputError& e) {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    }
}

} // namespace sluice::core

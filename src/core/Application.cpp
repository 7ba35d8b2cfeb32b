// SPDX-License-Identifier: Apache-2.0
#include "Application.hpp"

#include "Clock.hpp"
#include "InputError.hpp"
#include "Version.hpp"

#include <omp.h>
#include <unistd.h>

#include <array>
#include <ctime>
#include <exception>
#include <iostream>
#include <sstream>

namespace sluice::core {

std::optional<std::string> Arguments::value(const std::string& name) const {
    const auto it = options.find(name);
    if (it == options.end()) {
        return std::nullopt;
    }
    return it->second;
}

int threadCount() {
    return omp_get_max_threads();
}

namespace {
int processCount = 1;
} // namespace

void setProcessCount(int n) {
    processCount = n;
}

namespace {

/// The options every application has, then its own.
std::vector<Option> allOptions(const std::vector<Option>& own) {
    std::vector<Option> all{
        {"-case", "<dir>", "the case directory (default: the working directory)"}};
    all.insert(all.end(), own.begin(), own.end());
    all.push_back({"-version", "", "print the version and the git commit, and exit"});
    all.push_back({"-help", "", "print this, and exit"});
    return all;
}

std::string usage(const std::string& name, const std::vector<Option>& all) {
    std::string u = "usage: " + name;
    for (const auto& o : all) {
        u += " [" + o.name + (o.argument.empty() ? "" : " " + o.argument) + "]";
    }
    return u;
}

void printHelp(const std::string& name, const std::string& purpose,
               const std::vector<Option>& all) {
    std::size_t width = 0;
    for (const auto& o : all) {
        width = std::max(width, o.name.size() + (o.argument.empty() ? 0 : 1 + o.argument.size()));
    }
    std::cout << "Usage: " << usage(name, all).substr(7) << "\n\n" << purpose << "\n\n";
    for (const auto& o : all) {
        const std::string left = o.name + (o.argument.empty() ? "" : " " + o.argument);
        std::cout << "  " << left << std::string(width - left.size() + 2, ' ') << o.help << "\n";
    }
}

std::string now(const char* format) {
    const std::time_t t = std::time(nullptr);
    std::array<char, 64> buffer{};
    std::tm local{};
    localtime_r(&t, &local);
    std::strftime(buffer.data(), buffer.size(), format, &local);
    return buffer.data();
}

std::string hostName() {
    std::array<char, 256> buffer{};
    return gethostname(buffer.data(), buffer.size() - 1) == 0 ? std::string(buffer.data())
                                                              : std::string("unknown");
}

void printBanner(const std::string& name, int argc, char** argv,
                 const std::filesystem::path& caseDir) {
    std::string exec = name;
    for (int i = 1; i < argc; ++i) {
        exec += std::string(" ") + argv[i];
    }
    std::cout << "Build   : " << versionLine() << "\n"
              << "Exec    : " << exec << "\n"
              << "Date    : " << now("%b %d %Y") << "\n"
              << "Time    : " << now("%H:%M:%S") << "\n"
              << "Host    : " << hostName() << "\n"
              << "PID     : " << getpid() << "\n"
              << "Case    : "
              << std::filesystem::weakly_canonical(std::filesystem::absolute(caseDir)).string()
              << "\n"
              << "nProcs  : " << processCount << "\n"
              << "Threads : " << threadCount() << " (OpenMP; OMP_NUM_THREADS sets it)\n\n";
}

} // namespace

int runApplication(const std::string& name, const std::string& purpose, int argc, char** argv,
                   const std::function<int(const Arguments&)>& body,
                   const std::vector<Option>& options, bool banner) {
    (void)clockSeconds(); // ClockTime counts from here at the latest
    const auto all = allOptions(options);
    Arguments args;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.size() > 2 && a[0] == '-' && a[1] == '-') {
            a = a.substr(1); // --case as -case
        }
        if (a == "-help" || a == "-h") {
            printHelp(name, purpose, all);
            return 0;
        }
        if (a == "-version") {
            std::cout << name << " (" << versionLine() << ")\n";
            return 0;
        }
        const Option* known = nullptr;
        for (const auto& o : all) {
            known = o.name == a ? &o : known;
        }
        if (known == nullptr) {
            std::cerr << "Error: " << name << ": unknown option '" << argv[i] << "' ("
                      << usage(name, all) << ")\n";
            return 1;
        }
        std::string value;
        if (!known->argument.empty()) {
            if (i + 1 >= argc) {
                std::cerr << "Error: " << name << ": " << a << " needs "
                          << (a == "-case" ? std::string("the case directory") : known->argument)
                          << " after it (" << usage(name, all) << ")\n";
                return 1;
            }
            value = argv[++i];
        }
        if (a == "-case") {
            args.caseDir = value;
        } else {
            args.options[a] = value;
        }
    }
    if (banner) {
        printBanner(name, argc, argv, args.caseDir);
    }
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

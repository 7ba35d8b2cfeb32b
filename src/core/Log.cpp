#include "Log.hpp"

#include <atomic>
#include <iostream>

namespace sluice::core {

namespace {
std::atomic<int> warnings{0};
}

void info(const std::string& message) {
    std::cout << message << '\n';
}

void warning(const std::string& message) {
    ++warnings;
    std::cerr << "Warning: " << message << '\n';
}

int warningCount() {
    return warnings.load();
}

} // namespace sluice::core

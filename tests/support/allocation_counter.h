#pragma once
// Counts C++ heap allocations (operator new) on this thread, for tests that check a per-frame
// path allocates nothing. Linked only into the test programs that use it.
#include <cstddef>

namespace phong::test {

// False in AddressSanitizer builds, where the sanitizer owns operator new and replacing it would
// mix two allocators; the tests that count skip there and run in the normal build.
bool allocationCountingAvailable();
std::size_t allocationsSoFar();

// Allocations made while it lived.
class AllocationCount {
public:
    AllocationCount() : start_(allocationsSoFar()) {}
    std::size_t count() const { return allocationsSoFar() - start_; }

private:
    std::size_t start_;
};

} // namespace phong::test

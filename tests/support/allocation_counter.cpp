#include "allocation_counter.h"

#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)

namespace phong::test {
bool allocationCountingAvailable() { return false; }
std::size_t allocationsSoFar() { return 0; }
} // namespace phong::test

#else

namespace {
thread_local std::size_t allocations = 0; // this thread's count; other threads' work is not ours
}

namespace phong::test {
bool allocationCountingAvailable() { return true; }
std::size_t allocationsSoFar() { return allocations; }
} // namespace phong::test

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#endif

// A counting malloc/calloc/realloc interposer (it also counts operator new, which calls
// malloc). Link incontact_heap_counter into a test to use it.
#pragma once

#include <cstddef>

namespace incontact::test {

// Allocations (malloc, calloc, realloc, aligned variants) since the process started.
std::size_t heap_allocations();

// Counts allocations made while it is alive.
class HeapScope {
 public:
  HeapScope() : start_(heap_allocations()) {}
  std::size_t allocations() const { return heap_allocations() - start_; }

 private:
  std::size_t start_;
};

}  // namespace incontact::test

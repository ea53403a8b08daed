// Must NOT link: the heap guard (target.cmake) turns this allocation into a link error.
// tests/target/firmware/CMakeLists.txt builds it in a test that expects that exact error.
#include <cstdlib>
#include <new>

#include "platform.hpp"

int incontact::target::firmware_main() {
#ifdef INCONTACT_VIOLATE_WITH_NEW
  int* volatile p = new int(3);  // volatile: the compiler may not elide new/delete
  const int v = *p;
  delete p;
  return v;
#else
  void* volatile p = std::malloc(16);
  std::free(p);
  return 0;
#endif
}

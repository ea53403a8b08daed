// printf into a std::string, whole whatever its length.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace incontact::host {

inline std::string format(const char* f, ...) __attribute__((format(printf, 1, 2)));
inline std::string format(const char* f, ...) {
  va_list values;
  va_start(values, f);
  va_list again;
  va_copy(again, values);
  const int n = std::vsnprintf(nullptr, 0, f, values);
  va_end(values);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), out.size() + 1, f, again);
  va_end(again);
  return out;
}

}  // namespace incontact::host

// The project's one number writer: the shortest decimal text that reads back as the same
// value (std::to_chars without a format or precision), so files round-trip bit for bit.
// Pure, header-only, no heap. Only what is written is linked: a firmware that formats
// integers alone never pulls in the floating-point formatter.
#pragma once

#include <charconv>
#include <cstddef>
#include <system_error>
#include <type_traits>

namespace incontact {

class NumberText {
 public:
  // Any integer up to 64 bits, float or double.
  template <class T>
  explicit NumberText(T v) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool> && sizeof(T) <= 8, "a number");
    const std::to_chars_result r = std::to_chars(text_, text_ + kCapacity, v);
    size_ = r.ec == std::errc() ? static_cast<std::size_t>(r.ptr - text_) : 0;  // 32 always suffice
    text_[size_] = '\0';
  }

  const char* c_str() const { return text_; }
  const char* begin() const { return text_; }
  const char* end() const { return text_ + size_; }
  std::size_t size() const { return size_; }

 private:
  // The longest shortest forms: "-2.2250738585072014e-308" (24), "-9223372036854775808" (20).
  static constexpr std::size_t kCapacity = 32;
  char text_[kCapacity + 1];
  std::size_t size_ = 0;
};

}  // namespace incontact

// A tiny line formatter for the firmware console: strings, integers, hex, floats in
// scientific notation and exact hex bits. Replaces printf, which pulls in the heap
// (docs/porting.md). Lines longer than the buffer are cut.
#pragma once

#include <cstdint>
#include <cstring>

#include "platform.hpp"

namespace incontact::target {

class Line {
 public:
  Line& str(const char* s) {
    while (*s && n_ < kCapacity) buf_[n_++] = *s++;
    return *this;
  }
  Line& ch(char c) {
    if (n_ < kCapacity) buf_[n_++] = c;
    return *this;
  }
  Line& num(long long v) {
    if (v < 0) {
      ch('-');
      return unum(0ull - static_cast<unsigned long long>(v));
    }
    return unum(static_cast<unsigned long long>(v));
  }
  Line& unum(unsigned long long v) {
    char digits[20];
    int count = 0;
    do {
      digits[count++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0 && count < 20);
    while (count > 0) ch(digits[--count]);
    return *this;
  }
  Line& hex(std::uint64_t v, int min_digits = 8) {
    str("0x");
    int count = 16;
    while (count > min_digits && ((v >> (4 * (count - 1))) & 0xF) == 0) --count;
    for (int i = count - 1; i >= 0; --i) ch("0123456789abcdef"[(v >> (4 * i)) & 0xF]);
    return *this;
  }
  // d.dddddde[+-]XX: approximate (for people); bits() gives the exact value.
  Line& sci(double v, int decimals = 6) {
    if (v != v) return str("nan");
    if (v < 0) { ch('-'); v = -v; }
    if (v > 1.7976931348623157e308) return str("inf");
    int exponent = 0;
    if (v != 0.0) {
      for (int i = 0; i < 400 && v >= 10.0; ++i) { v /= 10.0; ++exponent; }
      for (int i = 0; i < 400 && v < 1.0; ++i) { v *= 10.0; --exponent; }
    }
    double scale = 1.0;
    for (int i = 0; i < decimals; ++i) scale *= 10.0;
    auto mantissa = static_cast<unsigned long long>(v * scale + 0.5);
    const auto limit = static_cast<unsigned long long>(10.0 * scale);
    if (mantissa >= limit) { mantissa /= 10; ++exponent; }
    const auto whole = static_cast<unsigned long long>(scale);
    unum(mantissa / whole).ch('.');
    char frac[20];
    unsigned long long rest = mantissa % whole;
    for (int i = decimals - 1; i >= 0; --i) { frac[i] = static_cast<char>('0' + rest % 10); rest /= 10; }
    for (int i = 0; i < decimals; ++i) ch(frac[i]);
    ch('e').ch(exponent < 0 ? '-' : '+');
    const int e = exponent < 0 ? -exponent : exponent;
    if (e < 10) ch('0');
    return num(e);
  }
  Line& sci(float v, int decimals = 6) { return sci(static_cast<double>(v), decimals); }
  Line& bits(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return hex(u, 16);
  }
  Line& bits(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, sizeof u);
    return hex(u, 8);
  }
  void endl() {
    ch('\n');
    flush();
  }
  void flush() {
    buf_[n_ < kCapacity ? n_ : kCapacity] = '\0';
    write(buf_);
    n_ = 0;
  }

 private:
  static constexpr int kCapacity = 510;
  char buf_[kCapacity + 2] = {};
  int n_ = 0;
};

}  // namespace incontact::target

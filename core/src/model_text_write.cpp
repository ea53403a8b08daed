// Number formatting for saving model files (host side; separate so that a firmware that only
// reads models never links the floating-point formatter).
#include <charconv>
#include <cstring>

#include "incontact/model_text.hpp"

namespace incontact::text {

Writer::Writer(char* data, std::size_t capacity) : data_(data), capacity_(capacity) {
  if (capacity_ > 0) data_[0] = '\0';
}

Writer& Writer::put(const char* s) {
  const std::size_t n = std::strlen(s);
  if (size_ + n + 1 > capacity_) {
    overflow_ = true;
    return *this;
  }
  std::memcpy(data_ + size_, s, n);
  size_ += n;
  data_[size_] = '\0';
  return *this;
}

Writer& Writer::put(long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf - 1, v);
  *r.ptr = '\0';
  return put(buf);
}

namespace {
template <typename T>
void format_shortest(Writer& w, T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf - 1, v);  // shortest round-trip form
  *r.ptr = '\0';
  w.put(buf);
}
}  // namespace

Writer& Writer::number(double v) {
  format_shortest(*this, v);
  return *this;
}

Writer& Writer::number(float v) {
  format_shortest(*this, v);
  return *this;
}

}  // namespace incontact::text

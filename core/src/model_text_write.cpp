// Number formatting for saving model files (host side; separate so that a firmware that only
// reads models never links the floating-point formatter).
#include <cstring>

#include "incontact/model_text.hpp"
#include "incontact/number_text.hpp"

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

Writer& Writer::put(long v) { return put(NumberText(v).c_str()); }

Writer& Writer::number(double v) { return put(NumberText(v).c_str()); }

Writer& Writer::number(float v) { return put(NumberText(v).c_str()); }

}  // namespace incontact::text

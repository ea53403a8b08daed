// The fuzz targets' reader of the fuzz input: bytes, little-endian integers and floats (any
// bits: NaN, infinities, huge), zero once the input is used up; and require(), which aborts.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace incontact::fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | (static_cast<std::uint32_t>(u16()) << 16); }
  float f32() {
    std::uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) bits |= static_cast<std::uint32_t>(byte()) << (8 * i);
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
  }
  // Copies up to n bytes; returns how many.
  std::size_t take(std::uint8_t* out, std::size_t n) {
    const std::size_t k = (size_ - at_) < n ? (size_ - at_) : n;
    if (k > 0) std::memcpy(out, data_ + at_, k);
    at_ += k;
    return k;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

inline void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace incontact::fuzz

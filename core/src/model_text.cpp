// Text scanning and number parsing for the model file (see model_file.hpp).
#include "incontact/model_text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>

#include "incontact/number_text.hpp"

namespace incontact::text {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }
}  // namespace

bool Reader::next(Line& line) {
  while (pos_ < end_) {
    const char* eol = pos_;
    while (eol < end_ && *eol != '\n') ++eol;
    ++line_;
    const char* p = pos_;
    const char* stop = p;
    while (stop < eol && *stop != '#') ++stop;  // a comment runs to the end of the line
    pos_ = eol < end_ ? eol + 1 : eol;

    line.number = line_;
    line.count = 0;
    bool have_key = false;
    while (p < stop) {
      while (p < stop && is_space(*p)) ++p;
      if (p >= stop) break;
      const char* b = p;
      while (p < stop && !is_space(*p)) ++p;
      if (!have_key) {
        line.key = {b, p};
        have_key = true;
      } else {
        if (line.count < kMaxTokens) line.tokens[line.count] = {b, p};
        ++line.count;
      }
    }
    if (have_key) return true;
  }
  return false;
}

bool span_equals(Span s, const char* text) {
  const std::size_t n = std::strlen(text);
  return static_cast<std::size_t>(s.end - s.begin) == n && std::memcmp(s.begin, text, n) == 0;
}

namespace {

// Whether a number that from_chars found out of range is tiny (it underflows to zero) rather
// than huge: the position of its first significant digit plus its exponent, in powers of the
// base (hex: 16 for digits, 2 for the exponent), is then negative. [b, e) is the unsigned text.
bool below_one(const char* b, const char* e, bool hex) {
  long leading = 0;  // significant digits before the point, or minus the zeros after it
  bool significant = false, point = false;
  const char* p = b;
  for (; p < e; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == '.') {
      point = true;
    } else if (hex ? std::isxdigit(c) : std::isdigit(c)) {
      if (c != '0') significant = true;
      if (!point && significant) ++leading;
      if (point && !significant) --leading;
    } else {
      break;
    }
  }
  if (!significant) return true;
  long exponent = 0;
  if (p < e && (*p == 'e' || *p == 'E' || *p == 'p' || *p == 'P')) {
    ++p;
    const bool negative = p < e && *p == '-';
    if (p < e && (*p == '-' || *p == '+')) ++p;
    const auto r = std::from_chars(p, e, exponent);
    if (r.ec == std::errc::result_out_of_range) return negative;  // the exponent alone decides
    if (negative) exponent = -exponent;
  }
  return (hex ? 4 * leading : leading) + exponent < 0;
}

template <typename T>
NumberStatus parse_floating(Span s, T& out) {
  const char* b = s.begin;
  const char* e = s.end;
  bool negative = false;
  if (b < e && (*b == '+' || *b == '-')) {
    negative = *b == '-';
    ++b;
  }
  std::chars_format format = std::chars_format::general;
  if (e - b > 2 && b[0] == '0' && (b[1] == 'x' || b[1] == 'X')) {
    b += 2;
    format = std::chars_format::hex;
  }
  // from_chars takes no sign after our own and no "0x" prefix; it must consume everything.
  if (b >= e || *b == '+' || *b == '-') return NumberStatus::not_a_number;
  T v{};
  const auto r = std::from_chars(b, e, v, format);
  if (r.ec == std::errc::result_out_of_range) {
    // A value too small for T is zero (a float model from a double file: e-61 probabilities).
    if (r.ptr != e) return NumberStatus::not_a_number;
    if (!below_one(b, e, format == std::chars_format::hex)) return NumberStatus::not_finite;
    v = T(0);
  }
  if (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) return NumberStatus::not_a_number;
  if (r.ptr != e) return NumberStatus::not_a_number;
  if (!std::isfinite(v)) return NumberStatus::not_finite;
  out = negative ? -v : v;
  return NumberStatus::ok;
}

}  // namespace

NumberStatus parse_number(Span s, double& out) { return parse_floating(s, out); }
NumberStatus parse_number(Span s, float& out) { return parse_floating(s, out); }

bool parse_int(Span s, long& out) {
  const char* b = s.begin;
  if (b < s.end && *b == '+') ++b;
  long v = 0;
  const auto r = std::from_chars(b, s.end, v);
  if (r.ec != std::errc() || r.ptr != s.end || b == s.end) return false;
  out = v;
  return true;
}

Message::Message(char* data, std::size_t capacity) : data_(data), capacity_(capacity) {
  if (capacity_ > 0) data_[0] = '\0';
}

Message& Message::put(const char* s) {
  while (*s && size_ + 1 < capacity_) data_[size_++] = *s++;
  if (capacity_ > 0) data_[size_] = '\0';
  return *this;
}

Message& Message::put(Span s) {
  // Quote at most 40 characters of the offending text, unprintable bytes as '?'.
  int n = 0;
  for (const char* p = s.begin; p < s.end && size_ + 1 < capacity_ && n < 40; ++p, ++n) {
    const unsigned char c = static_cast<unsigned char>(*p);
    data_[size_++] = (c >= 0x20 && c < 0x7f) ? *p : '?';
  }
  if (s.end - s.begin > 40) put("...");
  if (capacity_ > 0) data_[size_] = '\0';
  return *this;
}

Message& Message::put(long v) { return put(NumberText(v).c_str()); }

}  // namespace incontact::text

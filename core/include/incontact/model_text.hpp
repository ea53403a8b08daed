// Line scanning, number parsing and formatting for the model file (model_file.hpp). Works on
// caller buffers only: no heap, no locale, no exceptions.
#pragma once

#include <cstddef>

namespace incontact::text {

inline constexpr int kMaxTokens = 24;  // the longest row is ObsDim (20) numbers
inline constexpr int kKeyCapacity = 32;

struct Span {
  const char* begin = nullptr;
  const char* end = nullptr;
};

// One non-blank, non-comment line: a key and the tokens after it. count is the number of
// tokens found, which may exceed kMaxTokens (only the first kMaxTokens are kept).
struct Line {
  int number = 0;
  Span key;
  Span tokens[kMaxTokens];
  int count = 0;
};

class Reader {
 public:
  Reader(const char* data, std::size_t size) : pos_(data), end_(data + size) {}
  // Next content line; '#' starts a comment. Returns false at the end of the text.
  bool next(Line& line);
  int line_number() const { return line_; }

 private:
  const char* pos_;
  const char* end_;
  int line_ = 0;
};

bool span_equals(Span s, const char* text);

enum class NumberStatus { ok, not_a_number, not_finite };
// Decimal (C locale) or hexadecimal ("0x1.8p+3") numbers, optionally signed; inf and nan are
// refused. Parsed straight into the target type, so a float model round-trips bit-exactly.
NumberStatus parse_number(Span s, double& out);
NumberStatus parse_number(Span s, float& out);
// A whole number written as an integer.
bool parse_int(Span s, long& out);

// Bounded message builder (no printf: it would pull the heap into a firmware).
class Message {
 public:
  Message(char* data, std::size_t capacity);
  Message& put(const char* s);
  Message& put(Span s);
  Message& put(long v);

 private:
  char* data_;
  std::size_t capacity_;
  std::size_t size_ = 0;
};

// Bounded text writer for saving; overflow() tells whether everything fitted.
class Writer {
 public:
  Writer(char* data, std::size_t capacity);
  Writer& put(const char* s);
  Writer& put(long v);
  // The shortest decimal text that reads back to exactly the same value.
  Writer& number(double v);
  Writer& number(float v);
  std::size_t size() const { return size_; }
  bool overflow() const { return overflow_; }

 private:
  char* data_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool overflow_ = false;
};

}  // namespace incontact::text

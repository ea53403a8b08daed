// The demonstration CSV parser (docs/demo-format.md). Works on a byte buffer that need not be
// NUL-terminated; no heap.
#include "incontact/learn/demo_csv.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace incontact::learn {

const char* to_string(DemoError e) {
  switch (e) {
    case DemoError::none: return "ok";
    case DemoError::empty_file: return "empty file";
    case DemoError::missing_column: return "missing column";
    case DemoError::unknown_column: return "unknown column";
    case DemoError::field_count: return "wrong number of fields";
    case DemoError::empty_field: return "empty field";
    case DemoError::not_a_number: return "not a number";
    case DemoError::non_finite: return "NaN or infinite value";
    case DemoError::field_too_long: return "field too long";
    case DemoError::quaternion_not_unit: return "quaternion not unit";
    case DemoError::time_not_increasing: return "time not increasing";
    case DemoError::time_gap: return "gap in time";
    case DemoError::period_irregular: return "irregular period";
    case DemoError::too_few_samples: return "too few samples";
    case DemoError::too_many_samples: return "too many samples";
    case DemoError::too_many_demos: return "too many demonstrations";
    case DemoError::period_mismatch: return "period differs between demonstrations";
    case DemoError::empty_line: return "empty line";
    case DemoError::out_of_range: return "value out of range";
  }
  return "unknown";
}

void set_diagnostic(DemoDiagnostic& diagnostic, DemoError error, const char* file_name, int line, int column,
                    const char* text) {
  diagnostic.error = error;
  diagnostic.line = line;
  diagnostic.column = column;
  if (line > 0 && column > 0) {
    std::snprintf(diagnostic.message, sizeof diagnostic.message, "%s:%d:%d: %s", file_name, line, column, text);
  } else if (line > 0) {
    std::snprintf(diagnostic.message, sizeof diagnostic.message, "%s:%d: %s", file_name, line, text);
  } else {
    std::snprintf(diagnostic.message, sizeof diagnostic.message, "%s: %s", file_name, text);
  }
}

namespace detail {
void copy_name(char* out, std::size_t capacity, const char* name) {
  std::snprintf(out, capacity, "%s", name);
}
}  // namespace detail

namespace {

constexpr int kMaxColumns = 14;
constexpr const char* kColumns[kMaxColumns] = {"t",  "x",  "y",  "z",  "qw", "qx", "qy",
                                               "qz", "fx", "fy", "fz", "tx", "ty", "tz"};
constexpr int kFieldCapacity = 64;
// Bounds that keep every derived velocity finite: |value| <= 1e12 and a period >= 1 us.
constexpr double kMaxMagnitude = 1e12;

// A field of a line: [begin, end) in the buffer, and its 1-based character column.
struct Field {
  std::size_t begin;
  std::size_t end;
  int column;
};

bool field_equals(const char* data, const Field& f, const char* name) {
  const std::size_t n = std::strlen(name);
  return f.end - f.begin == n && std::memcmp(data + f.begin, name, n) == 0;
}

// Copies a field into a NUL-terminated buffer (truncated) for messages.
void field_text(const char* data, const Field& f, char* out, std::size_t capacity) {
  std::size_t n = f.end - f.begin;
  if (n >= capacity) n = capacity - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = data[f.begin + i];
    out[i] = (c >= 32 && c < 127) ? c : '?';
  }
  out[n] = '\0';
}

bool is_non_finite_word(const char* s) {
  if (*s == '+' || *s == '-') ++s;
  char lower[16];
  std::size_t n = 0;
  for (; s[n] && n + 1 < sizeof lower; ++n) {
    const char c = s[n];
    lower[n] = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  lower[n] = '\0';
  return !std::strcmp(lower, "nan") || !std::strcmp(lower, "inf") || !std::strcmp(lower, "infinity");
}

// A decimal number: [+-] digits [. digits] [(e|E) [+-] digits]; no spaces, no hex, no words.
bool is_decimal(const char* s) {
  std::size_t i = 0;
  if (s[i] == '+' || s[i] == '-') ++i;
  int digits = 0;
  while (s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (s[i] == '.') {
    ++i;
    while (s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (s[i] == 'e' || s[i] == 'E') {
    ++i;
    if (s[i] == '+' || s[i] == '-') ++i;
    int exp_digits = 0;
    while (s[i] >= '0' && s[i] <= '9') ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return s[i] == '\0';
}

class Parser {
 public:
  Parser(const char* file_name, const char* data, std::size_t size, DemoDiagnostic& diagnostic)
      : file_(file_name), data_(data), size_(size), diagnostic_(diagnostic) {}

  // Splits the line starting at pos into fields (up to capacity+1 so an extra one is seen).
  // Returns the number of fields; next is the start of the following line; line_end is the
  // end of this line's content (without \r\n).
  int split(std::size_t pos, Field* fields, int capacity, std::size_t& next, std::size_t& line_end) const {
    std::size_t end = pos;
    while (end < size_ && data_[end] != '\n') ++end;
    next = end < size_ ? end + 1 : end;
    if (end > pos && data_[end - 1] == '\r') --end;
    line_end = end;
    int count = 0;
    std::size_t begin = pos;
    for (std::size_t i = pos; i <= end; ++i) {
      if (i == end || data_[i] == ',') {
        if (count < capacity) fields[count] = Field{begin, i, static_cast<int>(begin - pos) + 1};
        ++count;
        begin = i + 1;
      }
    }
    return count;
  }

  DemoError fail(DemoError e, int line, int column, const char* text) {
    set_diagnostic(diagnostic_, e, file_, line, column, text);
    return e;
  }

  DemoError number(const Field& f, int line, const char* column_name, double& out) {
    char text[kFieldCapacity + 1];
    char message[200];
    if (f.end == f.begin) {
      std::snprintf(message, sizeof message, "column %s: empty field", column_name);
      return fail(DemoError::empty_field, line, f.column, message);
    }
    if (f.end - f.begin > kFieldCapacity) {
      std::snprintf(message, sizeof message, "column %s: field longer than %d characters", column_name,
                    kFieldCapacity);
      return fail(DemoError::field_too_long, line, f.column, message);
    }
    field_text(data_, f, text, sizeof text);
    for (std::size_t i = f.begin; i < f.end; ++i) {
      if (data_[i] == '\0') {
        std::snprintf(message, sizeof message, "column %s: not a number '%s'", column_name, text);
        return fail(DemoError::not_a_number, line, f.column, message);
      }
    }
    if (is_non_finite_word(text)) {
      std::snprintf(message, sizeof message, "column %s: NaN or infinite value '%s'", column_name, text);
      return fail(DemoError::non_finite, line, f.column, message);
    }
    if (!is_decimal(text)) {
      std::snprintf(message, sizeof message, "column %s: not a number '%s'", column_name, text);
      return fail(DemoError::not_a_number, line, f.column, message);
    }
    out = std::strtod(text, nullptr);
    if (!std::isfinite(out)) {
      std::snprintf(message, sizeof message, "column %s: NaN or infinite value '%s'", column_name, text);
      return fail(DemoError::non_finite, line, f.column, message);
    }
    if (std::fabs(out) > kMaxMagnitude) {
      std::snprintf(message, sizeof message, "column %s: value '%s' out of range (|v| <= %g)", column_name, text,
                    kMaxMagnitude);
      return fail(DemoError::out_of_range, line, f.column, message);
    }
    return DemoError::none;
  }

  const char* file_;
  const char* data_;
  std::size_t size_;
  DemoDiagnostic& diagnostic_;
};

}  // namespace

DemoError TimeColumn::next(double t, char* message, std::size_t size) {
  if (samples_ == 0) {
    first_ = t;
  } else {
    const double dt = t - previous_;
    if (!(dt > 0)) {
      std::snprintf(message, size, "column t: time %.9g does not increase (previous %.9g)", t, previous_);
      return DemoError::time_not_increasing;
    }
    if (samples_ == 1) {
      first_interval_ = dt;
      if (dt < kMinPeriod) {
        std::snprintf(message, size, "column t: period %.9g s below %g s", dt, kMinPeriod);
        return DemoError::period_irregular;
      }
    }
    if (options_.resample_period > 0) {
      // Resampled: intervals may vary; one longer than kResampleGapFactor x the larger of the
      // target period and the mean interval so far is a gap.
      const double mean = samples_ > 1 ? (previous_ - first_) / (samples_ - 1) : dt;
      const double limit = kResampleGapFactor * (mean > options_.resample_period ? mean : options_.resample_period);
      if (dt > limit) {
        std::snprintf(message, size, "column t: gap in time: interval %.9g s, more than %g x %.9g s", dt,
                      kResampleGapFactor, limit / kResampleGapFactor);
        return DemoError::time_gap;
      }
    } else {
      const double tolerance = options_.period_tolerance * first_interval_;
      if (dt > first_interval_ + tolerance) {
        std::snprintf(message, size, "column t: gap in time: interval %.9g s, period %.9g s", dt, first_interval_);
        return DemoError::time_gap;
      }
      if (dt < first_interval_ - tolerance) {
        std::snprintf(message, size, "column t: irregular period: interval %.9g s, period %.9g s", dt,
                      first_interval_);
        return DemoError::period_irregular;
      }
    }
  }
  previous_ = t;
  ++samples_;
  return DemoError::none;
}

DemoError parse_demo_csv(const char* file_name, const char* data, std::size_t size, int force_dim,
                         const DemoReadOptions& options, const RawSampleSink& sink, int& samples,
                         double& period, int& last_line, DemoDiagnostic& diagnostic) {
  diagnostic = DemoDiagnostic{};
  samples = 0;
  period = 0;
  last_line = 0;
  Parser p(file_name, data, size, diagnostic);
  const int columns = 8 + force_dim;
  char message[220];
  char text[kFieldCapacity + 1];
  if (size == 0) return p.fail(DemoError::empty_file, 0, 0, "empty file (expected a header row)");

  // Header (line 1).
  Field fields[kMaxColumns + 1];
  std::size_t next = 0;
  std::size_t line_end = 0;
  const int header_count = p.split(0, fields, kMaxColumns + 1, next, line_end);
  const int checked = header_count < columns ? header_count : columns;
  for (int k = 0; k < checked + (header_count > columns ? 1 : 0); ++k) {
    const Field& f = fields[k];
    field_text(data, f, text, sizeof text);
    if (k < columns && field_equals(data, f, kColumns[k])) continue;
    int known = -1;
    for (int c = 0; c < columns; ++c) {
      if (field_equals(data, f, kColumns[c])) known = c;
    }
    if (known < 0) {
      const bool torque = force_dim == 3 && (field_equals(data, f, "tx") || field_equals(data, f, "ty") ||
                                             field_equals(data, f, "tz"));
      std::snprintf(message, sizeof message, "unknown column '%s'%s", text,
                    torque ? " (a wrench demonstration: train with --wrench)" : "");
      return p.fail(DemoError::unknown_column, 1, f.column, message);
    }
    if (k >= columns) {
      std::snprintf(message, sizeof message, "unknown column '%s' (duplicate)", text);
      return p.fail(DemoError::unknown_column, 1, f.column, message);
    }
    std::snprintf(message, sizeof message, "missing column '%s' (found '%s' in its place)", kColumns[k], text);
    return p.fail(DemoError::missing_column, 1, f.column, message);
  }
  if (header_count < columns) {
    std::snprintf(message, sizeof message, "missing column '%s'", kColumns[header_count]);
    return p.fail(DemoError::missing_column, 1, static_cast<int>(line_end) + 1 > 0 ? static_cast<int>(line_end) + 1 : 1,
                  message);
  }

  // Data rows.
  std::size_t pos = next;
  int line = 1;
  TimeColumn time(options);
  int last_content_line = 1;
  int pending_empty_line = 0;  // an empty line is an error unless only empty lines follow
  for (; pos < size;) {
    ++line;
    const int count = p.split(pos, fields, kMaxColumns + 1, next, line_end);
    if (line_end == pos) {  // empty line
      if (pending_empty_line == 0) pending_empty_line = line;
      pos = next;
      continue;
    }
    if (pending_empty_line) return p.fail(DemoError::empty_line, pending_empty_line, 1, "empty line");
    if (count != columns) {
      const int column = count > columns ? fields[columns].column : static_cast<int>(line_end - pos) + 1;
      std::snprintf(message, sizeof message, "%d fields, the header has %d", count, columns);
      return p.fail(DemoError::field_count, line, column, message);
    }
    if (samples >= sink.capacity) {
      std::snprintf(message, sizeof message, "more than %d samples (the capacity of this build)", sink.capacity);
      return p.fail(DemoError::too_many_samples, line, 1, message);
    }
    double values[kMaxColumns];
    for (int k = 0; k < columns; ++k) {
      const DemoError e = p.number(fields[k], line, kColumns[k], values[k]);
      if (e != DemoError::none) return e;
    }
    const double norm =
        std::sqrt(values[4] * values[4] + values[5] * values[5] + values[6] * values[6] + values[7] * values[7]);
    if (!(std::fabs(norm - 1.0) <= options.quaternion_tolerance)) {
      std::snprintf(message, sizeof message, "column qw: quaternion norm %.9g is not 1 (tolerance %g)", norm,
                    options.quaternion_tolerance);
      return p.fail(DemoError::quaternion_not_unit, line, fields[4].column, message);
    }
    for (int k = 4; k < 8; ++k) values[k] /= norm;
    const DemoError te = time.next(values[0], message, sizeof message);
    if (te != DemoError::none) return p.fail(te, line, fields[0].column, message);
    sink.store(sink.context, samples, values);
    ++samples;
    last_content_line = line;
    pos = next;
  }
  if (samples < options.min_samples || samples < 2) {
    std::snprintf(message, sizeof message, "%d samples, at least %d needed", samples,
                  options.min_samples > 2 ? options.min_samples : 2);
    return p.fail(DemoError::too_few_samples, last_content_line, 1, message);
  }
  period = time.mean_interval();
  last_line = last_content_line;
  return DemoError::none;
}

}  // namespace incontact::learn

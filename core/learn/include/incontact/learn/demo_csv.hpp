// Demonstration CSV files (docs/demo-format.md): parsed from a caller's memory buffer into
// fixed-capacity storage, no heap, so the reader can be fuzzed. Every error names the file,
// the line and the column.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "incontact/learn/velocity_filter.hpp"
#include "incontact/types.hpp"

namespace incontact::learn {

enum class DemoError : std::uint8_t {
  none,
  empty_file,
  missing_column,
  unknown_column,
  field_count,
  empty_field,
  not_a_number,
  non_finite,
  field_too_long,
  quaternion_not_unit,
  time_not_increasing,
  time_gap,
  period_irregular,
  too_few_samples,
  too_many_samples,
  too_many_demos,
  period_mismatch,
  empty_line,
  out_of_range,
};

const char* to_string(DemoError e);

// What went wrong and where: line and column are 1-based (column counts characters); the
// message reads "FILE:LINE:COLUMN: column NAME: WHAT".
struct DemoDiagnostic {
  DemoError error = DemoError::none;
  int line = 0;
  int column = 0;
  char message[320] = {};
  bool ok() const { return error == DemoError::none; }
};

struct DemoReadOptions {
  // Every interval t_k - t_{k-1} must be within this fraction of the first interval, and the
  // periods of all demonstrations within it of the first demonstration's.
  double period_tolerance = 0.01;
  // | |q| - 1 | above this is an error; below it q is normalised.
  double quaternion_tolerance = 1e-3;
  // Fewer samples than this in a file is an error (the per-state minimum is checked by
  // check_demo_lengths once N is known).
  int min_samples = 2;
  // > 0: each file is resampled onto this period (s) (resample_demo): its intervals may vary,
  // and only a gap (TimeColumn) is an error.
  double resample_period = 0;
  // > 0: each demonstration's wrench is tared: the mean over its first tare_seconds
  // (tare_samples) is subtracted from every sample (a sensor offset; the demonstration starts
  // in free space). 0: as recorded.
  double tare_seconds = 0;
};

// The samples a tare averages: those within the first `seconds` at `period` (t - t_0 < seconds),
// at least one and at most `samples`.
inline int tare_samples(double seconds, double period, int samples) {
  const double n = std::ceil(seconds / period - 1e-9);
  return n < 1 ? 1 : (n > samples ? samples : static_cast<int>(n));
}

// The time column's rules, one sample at a time: time increases; the first interval is at least
// kMinPeriod; every interval within period_tolerance of the first (a longer one is a gap, a
// shorter one an irregular period), or, when resampling, no interval longer than
// kResampleGapFactor x the larger of the target period and the mean interval so far.
class TimeColumn {
 public:
  static constexpr double kMinPeriod = 1e-6;
  static constexpr double kResampleGapFactor = 3;
  explicit TimeColumn(const DemoReadOptions& options) : options_(options) {}
  // On an error, `message` reads "column t: ...".
  DemoError next(double t, char* message, std::size_t size);
  int samples() const { return samples_; }
  double mean_interval() const { return samples_ > 1 ? (previous_ - first_) / (samples_ - 1) : 0.0; }

 private:
  DemoReadOptions options_;
  int samples_ = 0;
  double first_ = 0, previous_ = 0, first_interval_ = 0;
};

// Receives each validated row: fields = t, x, y, z, qw, qx, qy, qz (normalised), forces
// (force_dim of them).
struct RawSampleSink {
  void (*store)(void* context, int index, const double* fields);
  void* context;
  int capacity;  // rows beyond this are an error (too_many_samples)
};

// The format-level parser (header, numbers, quaternion norm, time). On success sets samples,
// period (the mean interval) and last_line.
DemoError parse_demo_csv(const char* file_name, const char* data, std::size_t size, int force_dim,
                         const DemoReadOptions& options, const RawSampleSink& sink, int& samples,
                         double& period, int& last_line, DemoDiagnostic& diagnostic);

// Formats "FILE:LINE:COLUMN: TEXT" into the diagnostic (line/column 0 are left out).
void set_diagnostic(DemoDiagnostic& diagnostic, DemoError error, const char* file_name, int line, int column,
                    const char* text);

// D demonstrations of up to MaxSamples samples each, as observations
// z = [x; xdot; q; qdot; f] (ObservationLayout), velocities from velocity_filter.hpp, every q
// on the hemisphere of the first demonstration's first quaternion.
template <int ForceDim, int MaxDemos, int MaxSamples>
struct DemoSet {
  static_assert(MaxDemos >= 1 && MaxSamples >= 2, "capacity");
  using Layout = ObservationLayout<ForceDim>;
  static constexpr int kForceDim = ForceDim;
  static constexpr int kMaxDemos = MaxDemos;
  static constexpr int kMaxSamples = MaxSamples;
  static constexpr int ObsDim = Layout::dim;
  using Observation = Vec<double, ObsDim>;

  int count = 0;
  std::array<int, MaxDemos> length{};
  std::array<double, MaxDemos> period{};
  std::array<int, MaxDemos> last_line{};
  std::array<std::array<char, 160>, MaxDemos> name{};
  std::array<double, MaxDemos> source_period{};  // the file's mean interval (differs when resampled)
  std::array<int, MaxDemos> source_samples{};
  std::array<Vec<double, ForceDim>, MaxDemos> tare{};  // subtracted from the wrench (DemoReadOptions)
  bool has_reference = false;
  Vec<double, 4> reference_orientation = Vec<double, 4>(1, 0, 0, 0);
  std::array<Observation, static_cast<std::size_t>(MaxDemos) * MaxSamples> z;
  // One file's rows as read (t, x, y, z, q, wrench), when it is resampled.
  std::array<std::array<double, 14>, MaxSamples> raw;

  const Observation* sequence(int d) const { return &z[static_cast<std::size_t>(d) * MaxSamples]; }
  Observation* sequence(int d) { return &z[static_cast<std::size_t>(d) * MaxSamples]; }
  int max_length() const {
    int m = 0;
    for (int d = 0; d < count; ++d) m = length[d] > m ? length[d] : m;
    return m;
  }
};

namespace detail {

template <class Set>
struct StoreContext {
  Set* set;
  typename Set::Observation* out;
};

// fields = t, x, y, z, q (4), wrench: into an observation's pose and force.
template <class Set>
void store_fields(typename Set::Observation& z, const double* fields) {
  using L = typename Set::Layout;
  z.setZero();
  for (int k = 0; k < 3; ++k) z(L::position + k) = fields[1 + k];
  for (int k = 0; k < 4; ++k) z(L::orientation + k) = fields[4 + k];
  for (int k = 0; k < Set::kForceDim; ++k) z(L::force + k) = fields[8 + k];
}

template <class Set>
void store_raw(void* context, int index, const double* fields) {
  auto* c = static_cast<StoreContext<Set>*>(context);
  store_fields<Set>(c->out[index], fields);
}

template <class Set>
void store_row(void* context, int index, const double* fields) {
  auto* c = static_cast<StoreContext<Set>*>(context);
  for (int k = 0; k < 8 + Set::kForceDim; ++k) c->set->raw[index][k] = fields[k];
}

// The raw rows of `set.raw` onto the period tau: t_k = t_0 + k tau for every t_k <= t_end;
// position and wrench linear between the two rows around t_k, the quaternion normalised
// linear (the later row's on the earlier's hemisphere). Returns the sample count, or -1 when
// more than `capacity`.
template <class Set>
int resample_rows(const Set& set, int rows, double tau, typename Set::Observation* out, int capacity) {
  const auto& raw = set.raw;
  const double t0 = raw[0][0], span = raw[rows - 1][0] - t0;
  const double last = std::floor(span / tau + 1e-9);
  if (last + 1 > capacity) return -1;
  const int count = static_cast<int>(last) + 1;
  int i = 0;
  double fields[14];
  for (int k = 0; k < count; ++k) {
    const double t = t0 + k * tau;
    while (i + 2 < rows && raw[i + 1][0] <= t) ++i;
    const auto& a = raw[i];
    const auto& b = raw[i + 1 < rows ? i + 1 : i];
    const double gap = b[0] - a[0];
    double u = gap > 0 ? (t - a[0]) / gap : 0.0;
    u = u < 0 ? 0.0 : (u > 1 ? 1.0 : u);
    fields[0] = t;
    for (int c = 1; c < 8 + Set::kForceDim; ++c) {
      if (c < 4 || c >= 8) fields[c] = a[c] + u * (b[c] - a[c]);
    }
    double dot = 0;
    for (int c = 4; c < 8; ++c) dot += a[c] * b[c];
    const double sign = dot < 0 ? -1.0 : 1.0;
    double norm = 0;
    for (int c = 4; c < 8; ++c) {
      fields[c] = a[c] + u * (sign * b[c] - a[c]);
      norm += fields[c] * fields[c];
    }
    norm = std::sqrt(norm);
    for (int c = 4; c < 8; ++c) fields[c] /= norm;
    store_fields<Set>(out[k], fields);
  }
  return count;
}

void copy_name(char* out, std::size_t capacity, const char* name);

}  // namespace detail

// Parses one file into the next slot of the set and derives its velocities. On error the set
// is unchanged (count not incremented) and the diagnostic says why.
template <int ForceDim, int MaxDemos, int MaxSamples>
DemoError add_demo_csv(DemoSet<ForceDim, MaxDemos, MaxSamples>& set, const char* file_name, const char* data,
                       std::size_t size, const DemoReadOptions& options, DemoDiagnostic& diagnostic) {
  using Set = DemoSet<ForceDim, MaxDemos, MaxSamples>;
  using L = typename Set::Layout;
  diagnostic = DemoDiagnostic{};
  if (set.count >= MaxDemos) {
    set_diagnostic(diagnostic, DemoError::too_many_demos, file_name, 0, 0,
                   "more demonstrations than the capacity of this build");
    return diagnostic.error;
  }
  const int d = set.count;
  detail::StoreContext<Set> context{&set, set.sequence(d)};
  const bool resample = options.resample_period > 0;
  const RawSampleSink sink{resample ? &detail::store_row<Set> : &detail::store_raw<Set>, &context, MaxSamples};
  int samples = 0;
  double period = 0;
  int last_line = 0;
  const DemoError e =
      parse_demo_csv(file_name, data, size, ForceDim, options, sink, samples, period, last_line, diagnostic);
  if (e != DemoError::none) return e;
  set.source_period[d] = period;
  set.source_samples[d] = samples;
  if (resample) {
    samples = detail::resample_rows(set, samples, options.resample_period, set.sequence(d), MaxSamples);
    if (samples < 2) {
      char text[160];
      std::snprintf(text, sizeof text, "resampled onto %.9g s: %s", options.resample_period,
                    samples < 0 ? "more samples than the capacity of this build" : "fewer than 2 samples");
      set_diagnostic(diagnostic, samples < 0 ? DemoError::too_many_samples : DemoError::too_few_samples, file_name,
                     last_line, 1, text);
      return diagnostic.error;
    }
    period = options.resample_period;
  }
  if (set.count > 0) {
    const double reference = set.period[0];
    const double diff = period > reference ? period - reference : reference - period;
    if (diff > options.period_tolerance * reference) {
      char text[160];
      std::snprintf(text, sizeof text, "column t: period %.9g s differs from %.9g s of the first demonstration",
                    period, reference);
      set_diagnostic(diagnostic, DemoError::period_mismatch, file_name, 3, 1, text);
      return diagnostic.error;
    }
  }
  auto* z = set.sequence(d);
  set.tare[d].setZero();
  if (options.tare_seconds > 0) {
    const int n = tare_samples(options.tare_seconds, period, samples);
    for (int t = 0; t < n; ++t) set.tare[d] += z[t].template segment<ForceDim>(L::force);
    set.tare[d] /= static_cast<double>(n);
    for (int t = 0; t < samples; ++t) z[t].template segment<ForceDim>(L::force) -= set.tare[d];
  }
  if (!set.has_reference) {
    set.reference_orientation = z[0].template segment<4>(L::orientation);
    set.has_reference = true;
  }
  for (int t = 0; t < samples; ++t) {
    const Vec<double, 4> q = z[t].template segment<4>(L::orientation);
    z[t].template segment<4>(L::orientation) = incontact::on_hemisphere<double>(q, set.reference_orientation);
  }
  PoseDifferenceFilter<double> filter(period);
  for (int t = 0; t < samples; ++t) {
    Vec<double, 3> v;
    Vec<double, 4> w;
    filter.update(z[t].template segment<3>(L::position), z[t].template segment<4>(L::orientation), v, w);
    z[t].template segment<3>(L::velocity) = v;
    z[t].template segment<4>(L::orientation_rate) = w;
  }
  set.length[d] = samples;
  set.period[d] = period;
  set.last_line[d] = last_line;
  detail::copy_name(set.name[d].data(), set.name[d].size(), file_name);
  set.count = d + 1;
  return DemoError::none;
}

// Every demonstration must have at least min_per_state samples per state for n_states
// (k-bins needs them). The error names the file and its last line.
template <int ForceDim, int MaxDemos, int MaxSamples>
DemoError check_demo_lengths(const DemoSet<ForceDim, MaxDemos, MaxSamples>& set, int n_states,
                             int min_per_state, DemoDiagnostic& diagnostic) {
  diagnostic = DemoDiagnostic{};
  for (int d = 0; d < set.count; ++d) {
    if (set.length[d] < n_states * min_per_state) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "column t: demonstration has %d samples, fewer than %d per state for %d states",
                    set.length[d], min_per_state, n_states);
      set_diagnostic(diagnostic, DemoError::too_few_samples, set.name[d].data(), set.last_line[d], 1, text);
      return diagnostic.error;
    }
  }
  return DemoError::none;
}

}  // namespace incontact::learn

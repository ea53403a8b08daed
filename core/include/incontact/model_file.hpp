// The model file: a versioned line-based text format (docs/model-format.md), loaded from and
// saved to caller buffers. The loader is strict and every refusal names the line and field.
#pragma once

#include <cstddef>

#include "incontact/model.hpp"
#include "incontact/model_text.hpp"
#include "incontact/prepared_model.hpp"

namespace incontact {

inline constexpr long kModelFormatVersion = 1;

struct ModelFileError {
  int line = 0;           // 1-based, 0 when the error concerns no single line
  char message[224] = {};  // "line L: field 'F': ..."
  ModelCheck check{};     // set when the model parsed but failed validation
};

namespace model_file_detail {

using text::Line;
using text::Message;
using text::Reader;
using text::Span;

// Where each validated field was read, to name it when check_model refuses the model.
template <int N, int F>
struct FieldLines {
  int period = 0, t_max = 0, initial = 0, duration_mean = 0, duration_variance = 0;
  int stiffness_min = 0, stiffness_max = 0, damping = 0;
  int transition[N] = {}, mean[N] = {}, covariance[N] = {}, contact_probability[N] = {};
  int contact[F] = {};
};

inline void fail(ModelFileError& err, int line, const char* field, const char* what) {
  err.line = line;
  Message m(err.message, sizeof err.message);
  if (line > 0) m.put("line ").put(static_cast<long>(line)).put(": ");
  if (field) m.put("field '").put(field).put("': ");
  m.put(what);
}

// Reads the next line, which must be `key` followed by exactly `count` tokens.
inline bool expect(Reader& rd, Line& ln, const char* key, int count, ModelFileError& err) {
  if (!rd.next(ln)) {
    err.line = rd.line_number();
    Message(err.message, sizeof err.message)
        .put("line ").put(static_cast<long>(rd.line_number())).put(": unexpected end of file, expected field '")
        .put(key).put("'");
    return false;
  }
  if (!text::span_equals(ln.key, key)) {
    err.line = ln.number;
    Message(err.message, sizeof err.message)
        .put("line ").put(static_cast<long>(ln.number)).put(": expected field '").put(key).put("', found '")
        .put(ln.key).put("'");
    return false;
  }
  if (ln.count != count) {
    err.line = ln.number;
    Message(err.message, sizeof err.message)
        .put("line ").put(static_cast<long>(ln.number)).put(": field '").put(key).put("': expected ")
        .put(static_cast<long>(count)).put(count == 1 ? " value, found " : " values, found ")
        .put(static_cast<long>(ln.count));
    return false;
  }
  return true;
}

template <typename Scalar>
bool number(const Line& ln, int k, const char* key, Scalar& out, ModelFileError& err) {
  const text::NumberStatus s = text::parse_number(ln.tokens[k], out);
  if (s == text::NumberStatus::ok) return true;
  err.line = ln.number;
  Message(err.message, sizeof err.message)
      .put("line ").put(static_cast<long>(ln.number)).put(": field '").put(key).put("': value ")
      .put(static_cast<long>(k + 1)).put(" '").put(ln.tokens[k])
      .put(s == text::NumberStatus::not_finite ? "' is not finite" : "' is not a number");
  return false;
}

inline bool integer(const Line& ln, const char* key, long& out, ModelFileError& err) {
  if (text::parse_int(ln.tokens[0], out)) return true;
  err.line = ln.number;
  Message(err.message, sizeof err.message)
      .put("line ").put(static_cast<long>(ln.number)).put(": field '").put(key).put("': '").put(ln.tokens[0])
      .put("' is not an integer");
  return false;
}

// Reads `key` with Size numbers into v (any fixed-size Eigen vector or row expression).
template <typename Scalar, typename Target>
bool row(Reader& rd, Line& ln, const char* key, int size, Target&& v, ModelFileError& err) {
  if (!expect(rd, ln, key, size, err)) return false;
  for (int k = 0; k < size; ++k) {
    Scalar x{};
    if (!number(ln, k, key, x, err)) return false;
    v(k) = x;
  }
  return true;
}

inline bool expect_integer(Reader& rd, Line& ln, const char* key, long expected, const char* what,
                           ModelFileError& err) {
  long v = 0;
  if (!expect(rd, ln, key, 1, err) || !integer(ln, key, v, err)) return false;
  if (v == expected) return true;
  err.line = ln.number;
  Message(err.message, sizeof err.message)
      .put("line ").put(static_cast<long>(ln.number)).put(": field '").put(key).put("': ").put(v)
      .put(" but ").put(what).put(" ").put(expected);
  return false;
}

}  // namespace model_file_detail

// The shape a model file declares (its first three fields), so that a host tool can pick the
// compile-time SkillSpec to load it with.
struct ModelShape {
  long states = 0;
  long force_dim = 0;
  long t_max = 0;
};

inline bool peek_model_shape(const char* text, std::size_t size, ModelShape& shape, ModelFileError& err) {
  using namespace model_file_detail;
  err = ModelFileError{};
  Reader rd(text, size);
  Line ln;
  long version = 0;
  if (!expect(rd, ln, "incontact-model", 1, err) || !integer(ln, "incontact-model", version, err)) return false;
  if (version != kModelFormatVersion) {
    fail(err, ln.number, "incontact-model", "unsupported format version (this build reads version 1)");
    return false;
  }
  return expect(rd, ln, "states", 1, err) && integer(ln, "states", shape.states, err) &&
         expect(rd, ln, "force_dim", 1, err) && integer(ln, "force_dim", shape.force_dim, err) &&
         expect(rd, ln, "t_max", 1, err) && integer(ln, "t_max", shape.t_max, err);
}

// Parses a model file held in text[0..size). On failure returns false, err says why and
// where, and out is unspecified.
template <class Spec>
bool load_model(const char* text, std::size_t size, Model<Spec>& out, ModelFileError& err) {
  using namespace model_file_detail;
  using Scalar = typename Spec::Scalar;
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;
  constexpr int D = Spec::ObsDim;
  err = ModelFileError{};
  Reader rd(text, size);
  Line ln;
  FieldLines<N, F> at;

  if (!expect(rd, ln, "incontact-model", 1, err)) return false;
  long version = 0;
  if (!integer(ln, "incontact-model", version, err)) return false;
  if (version != kModelFormatVersion) {
    fail(err, ln.number, "incontact-model", "unsupported format version (this build reads version 1)");
    return false;
  }
  if (!expect_integer(rd, ln, "states", N, "this build expects", err)) return false;
  if (!expect_integer(rd, ln, "force_dim", F, "this build expects", err)) return false;

  long t_max = 0;
  if (!expect(rd, ln, "t_max", 1, err) || !integer(ln, "t_max", t_max, err)) return false;
  if (t_max < 1 || t_max > Spec::TMax) {
    err.line = ln.number;
    Message(err.message, sizeof err.message)
        .put("line ").put(static_cast<long>(ln.number)).put(": field 't_max': ").put(t_max)
        .put(" outside 1..").put(static_cast<long>(Spec::TMax)).put(" (this build's duration capacity)");
    return false;
  }
  out.t_max = static_cast<int>(t_max);
  at.t_max = ln.number;

  Vec<Scalar, 1> period;
  if (!row<Scalar>(rd, ln, "period", 1, period, err)) return false;
  out.period = period(0);
  at.period = ln.number;

  if (!row<Scalar>(rd, ln, "initial", N, out.initial, err)) return false;
  at.initial = ln.number;
  for (int j = 0; j < N; ++j) {
    if (!row<Scalar>(rd, ln, "transition", N, out.transition.row(j), err)) return false;
    at.transition[j] = ln.number;
  }
  if (!row<Scalar>(rd, ln, "duration_mean", N, out.duration_mean, err)) return false;
  at.duration_mean = ln.number;
  if (!row<Scalar>(rd, ln, "duration_variance", N, out.duration_variance, err)) return false;
  at.duration_variance = ln.number;

  for (int i = 0; i < N; ++i) {
    if (!expect_integer(rd, ln, "state", i, "expected state", err)) return false;
    if (!row<Scalar>(rd, ln, "mean", D, out.mean.col(i), err)) return false;
    at.mean[i] = ln.number;
    for (int r = 0; r < D; ++r) {
      if (!row<Scalar>(rd, ln, "covariance", D, out.covariance[i].row(r), err)) return false;
      if (r == 0) at.covariance[i] = ln.number;
    }
  }
  for (int j = 0; j < F; ++j) {
    Vec<Scalar, 4> c;
    if (!row<Scalar>(rd, ln, "contact", 4, c, err)) return false;
    out.contact[j] = ContactMixture<Scalar>{c(0), c(1), c(2), c(3)};
    at.contact[j] = ln.number;
  }
  for (int i = 0; i < N; ++i) {
    if (!row<Scalar>(rd, ln, "contact_probability", F, out.contact_probability.col(i), err)) return false;
    at.contact_probability[i] = ln.number;
  }
  if (!row<Scalar>(rd, ln, "stiffness_min", 6, out.stiffness_min, err)) return false;
  at.stiffness_min = ln.number;
  if (!row<Scalar>(rd, ln, "stiffness_max", 6, out.stiffness_max, err)) return false;
  at.stiffness_max = ln.number;
  if (!row<Scalar>(rd, ln, "damping", 6, out.damping, err)) return false;
  at.damping = ln.number;
  if (!expect(rd, ln, "end", 0, err)) return false;
  if (rd.next(ln)) {
    fail(err, ln.number, nullptr, "unexpected content after 'end'");
    return false;
  }

  // A model that parses must also be valid: name the field that makes it invalid.
  const ModelCheck check = check_model(out);
  if (check.ok()) return true;
  const int i = check.index;
  const auto pick = [i](const int* lines, int n) { return i >= 0 && i < n ? lines[i] : 0; };
  int line = 0;
  const char* field = nullptr;
  switch (check.error) {
    case ModelError::none: break;
    case ModelError::non_finite: field = "covariance"; line = pick(at.covariance, N); break;
    case ModelError::period_not_positive: field = "period"; line = at.period; break;
    case ModelError::t_max_out_of_range: field = "t_max"; line = at.t_max; break;
    case ModelError::initial_not_distribution: field = "initial"; line = at.initial; break;
    case ModelError::transition_negative:
    case ModelError::transition_self_loop:
    case ModelError::transition_row_not_stochastic: field = "transition"; line = pick(at.transition, N); break;
    case ModelError::covariance_not_symmetric:
    case ModelError::covariance_not_positive_definite: field = "covariance"; line = pick(at.covariance, N); break;
    case ModelError::orientation_mean_not_unit: field = "mean"; line = pick(at.mean, N); break;
    case ModelError::duration_mean_not_positive: field = "duration_mean"; line = at.duration_mean; break;
    case ModelError::duration_variance_not_positive: field = "duration_variance"; line = at.duration_variance; break;
    case ModelError::contact_mixture_invalid: field = "contact"; line = pick(at.contact, F); break;
    case ModelError::contact_probability_out_of_range:
      field = "contact_probability"; line = pick(at.contact_probability, N); break;
    case ModelError::stiffness_range_invalid: field = "stiffness_min"; line = at.stiffness_min; break;
    case ModelError::damping_negative: field = "damping"; line = at.damping; break;
  }
  err.line = line;
  err.check = check;
  Message m(err.message, sizeof err.message);
  if (line > 0) m.put("line ").put(static_cast<long>(line)).put(": ");
  if (field) m.put("field '").put(field).put("': ");
  m.put("invalid model: ").put(to_string(check.error));
  if (i >= 0) m.put(" (index ").put(static_cast<long>(i)).put(")");
  return false;
}

// Writes m in the format load_model reads. Returns false when capacity is too small; size
// gets the bytes written (without the terminating NUL).
template <class Spec>
bool save_model(const Model<Spec>& m, char* buffer, std::size_t capacity, std::size_t& size) {
  constexpr int N = Spec::N;
  constexpr int F = Spec::ForceDim;
  constexpr int D = Spec::ObsDim;
  text::Writer w(buffer, capacity);
  const auto values = [&w](const char* key, const auto& v, int n) {
    w.put(key);
    for (int k = 0; k < n; ++k) w.put(" ").number(v(k));
    w.put("\n");
  };
  w.put("# incontact model file (format: docs/model-format.md)\n");
  w.put("incontact-model ").put(kModelFormatVersion).put("\n");
  w.put("states ").put(static_cast<long>(N)).put("\n");
  w.put("force_dim ").put(static_cast<long>(F)).put("\n");
  w.put("t_max ").put(static_cast<long>(m.t_max)).put("\n");
  w.put("period ").number(m.period).put("\n");
  values("initial", m.initial, N);
  for (int j = 0; j < N; ++j) values("transition", m.transition.row(j), N);
  values("duration_mean", m.duration_mean, N);
  values("duration_variance", m.duration_variance, N);
  for (int i = 0; i < N; ++i) {
    w.put("state ").put(static_cast<long>(i)).put("\n");
    values("mean", m.mean.col(i), D);
    for (int r = 0; r < D; ++r) values("covariance", m.covariance[i].row(r), D);
  }
  for (int j = 0; j < F; ++j) {
    w.put("contact ").number(m.contact[j].phi).put(" ").number(m.contact[j].rate).put(" ")
        .number(m.contact[j].mean).put(" ").number(m.contact[j].stddev).put("\n");
  }
  for (int i = 0; i < N; ++i) values("contact_probability", m.contact_probability.col(i), F);
  values("stiffness_min", m.stiffness_min, 6);
  values("stiffness_max", m.stiffness_max, 6);
  values("damping", m.damping, 6);
  w.put("end\n");
  size = w.size();
  return !w.overflow();
}

// Capacity a saved model of this Spec needs at most (generous: 26 characters a number).
template <class Spec>
constexpr std::size_t model_file_capacity() {
  constexpr std::size_t D = Spec::ObsDim, N = Spec::N, F = Spec::ForceDim;
  return 1024 + 26 * (N * N + 4 * N + N * (D + D * D) + 4 * F + N * F + 18) + 32 * (N * (D + 2) + 2 * N + F + 16);
}

}  // namespace incontact

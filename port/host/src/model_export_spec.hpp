// The template half of the flash-header writer (model_export.hpp): one member of
// PreparedModel per HeaderWriter call, instantiated per (states, scalar) in the generated
// units (model_export.cpp.in).
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "incontact/host/model_export.hpp"
#include "incontact/host/model_io.hpp"
#include "incontact/model_file.hpp"
#include "incontact/prepared_model.hpp"

namespace incontact::host {

namespace model_export {

inline std::string literal(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%af", static_cast<double>(v));
  return buf;
}
inline std::string literal(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// Writes one member of PreparedModel as a constexpr array (column-major, Eigen's storage
// order) and the statement of fill() that copies it back. Every member goes through here.
template <typename Scalar>
class HeaderWriter {
 public:
  HeaderWriter(std::ostream& data, std::ostream& fill, const char* scalar_name)
      : data_(data), fill_(fill), scalar_(scalar_name) {}

  void scalar(const char* name, Scalar v) {
    data_ << "inline constexpr " << scalar_ << " " << name << " = " << literal(v) << ";\n";
    fill_ << "  p." << name << " = " << name << ";\n";
  }
  void integer(const char* name, int v) {
    data_ << "inline constexpr int " << name << " = " << v << ";\n";
    fill_ << "  p." << name << " = " << name << ";\n";
  }
  void mask(const char* name, std::uint8_t v) {
    data_ << "inline constexpr std::uint8_t " << name << " = " << int(v) << ";\n";
    fill_ << "  p." << name << " = " << name << ";\n";
  }
  template <std::size_t K>
  void masks(const char* name, const std::array<std::uint8_t, K>& a) {
    data_ << "inline constexpr std::uint8_t " << name << "[" << K << "] = {";
    for (std::size_t i = 0; i < K; ++i) data_ << (i == 0 ? "" : ", ") << int(a[i]);
    data_ << "};\n";
    fill_ << "  for (int i = 0; i < " << K << "; ++i) p." << name << "[i] = " << name << "[i];\n";
  }
  // rows x cols leading block of m (rows may be fewer than m's: the duration table).
  template <class M>
  void matrix(const char* name, const M& m, int rows = M::RowsAtCompileTime) {
    const int cols = static_cast<int>(M::ColsAtCompileTime);
    open_array(name, rows * cols);
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r) value(m(r, c));
    close_array();
    fill_ << "  p." << name << " = Eigen::Map<const incontact::Mat<" << scalar_ << ", " << rows << ", "
          << cols << ">>(" << name << ");\n";
  }
  template <class M, std::size_t K>
  void matrices(const char* name, const std::array<M, K>& a) {
    constexpr int rows = M::RowsAtCompileTime, cols = M::ColsAtCompileTime;
    open_array(name, static_cast<int>(K) * rows * cols);
    for (const M& m : a)
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r) value(m(r, c));
    close_array();
    fill_ << "  for (int i = 0; i < " << K << "; ++i) {\n"
          << "    p." << name << "[i] = Eigen::Map<const incontact::Mat<" << scalar_ << ", " << rows << ", "
          << cols << ">>(" << name << " + " << rows * cols << " * i);\n"
          << "  }\n";
  }

 private:
  void open_array(const char* name, int count) {
    data_ << "inline constexpr " << scalar_ << " " << name << "[" << count << "] = {";
    column_ = 0;
  }
  void value(Scalar v) {
    data_ << (column_ % 4 == 0 ? "\n    " : " ") << literal(v) << ",";
    ++column_;
  }
  void close_array() { data_ << "\n};\n"; }

  std::ostream& data_;
  std::ostream& fill_;
  const char* scalar_;
  int column_ = 0;
};

// The members of PreparedModel, in declaration order (prepared_model.hpp).
template <class Spec, class Writer>
void write_members(const PreparedModel<Spec>& p, int capacity, Writer& w) {
  w.scalar("period", p.period);
  w.integer("t_max", p.t_max);
  w.matrix("initial", p.initial);
  w.matrix("transition", p.transition);
  w.matrix("pose_mean", p.pose_mean);
  w.matrices("pose_cholesky", p.pose_cholesky);
  w.matrix("pose_log_normaliser", p.pose_log_normaliser);
  w.matrix("velocity_mean", p.velocity_mean);
  w.matrix("orientation_rate_mean", p.orientation_rate_mean);
  w.matrix("force_mean", p.force_mean);
  w.matrices("gain_velocity_position", p.gain_velocity_position);
  w.matrices("gain_rate_orientation", p.gain_rate_orientation);
  w.matrices("gain_force_orientation", p.gain_force_orientation);
  w.matrices("gain_force_position", p.gain_force_position);
  w.matrices("joint_gain_velocity", p.joint_gain_velocity);
  w.matrices("joint_gain_rate", p.joint_gain_rate);
  w.matrices("joint_gain_force", p.joint_gain_force);
  w.matrix("duration_pmf", p.duration_pmf, capacity);
  w.matrix("duration_expected", p.duration_expected);
  w.matrix("contact_probability", p.contact_probability);
  w.matrix("touch_scale", p.touch_scale);
  w.matrix("touch_expectation", p.touch_expectation);
  w.matrix("touch_onset", p.touch_onset);
  w.matrices("touch_pose_cholesky", p.touch_pose_cholesky);
  w.masks("touch_push_mask", p.touch_push_mask);
  w.mask("pushed_axes", p.pushed_axes);
  w.matrix("stiffness_min", p.stiffness_min);
  w.matrix("stiffness_max", p.stiffness_max);
  w.matrix("damping", p.damping);
  w.matrix("hemisphere", p.hemisphere);
}

// Loads and prepares the model text with Spec's Scalar and writes the header for
// SkillSpec<Scalar, N, capacity, F>.
template <class Spec>
ExportResult export_spec(const ExportRequest& rq, const std::string& text, const char* scalar_name) {
  using Scalar = typename Spec::Scalar;
  ExportResult result;
  auto model = std::make_unique<Model<Spec>>();
  if (!parse_model_file(rq.model_path, text, *model, result.message)) return result;
  auto prepared = std::make_unique<PreparedModel<Spec>>();
  const ModelCheck check = prepare(*model, *prepared);
  if (!check.ok()) {
    result.message = rq.model_path + ": " + to_string(check.error) + " (index " + std::to_string(check.index) + ")";
    return result;
  }
  const int capacity = rq.capacity > 0 ? rq.capacity : model->t_max;
  if (capacity < model->t_max || capacity > Spec::TMax) {
    result.status = ExportResult::Status::bad_request;
    result.message = "--capacity must be " + std::to_string(model->t_max) + ".." + std::to_string(Spec::TMax) +
                     " for this model";
    return result;
  }
  constexpr int N = Spec::N, F = Spec::ForceDim;

  std::ostringstream data, fill;
  HeaderWriter<Scalar> w(data, fill, scalar_name);
  write_members(*prepared, capacity, w);

  const std::size_t slash = rq.model_path.find_last_of('/');
  const std::string model_file = slash == std::string::npos ? rq.model_path : rq.model_path.substr(slash + 1);
  std::ostringstream h;
  h << "// Generated by `incontact export --scalar " << scalar_name << "` from " << model_file
    << ": do not edit.\n"
    << "// The prepared model (incontact::PreparedModel) as flash data; fill() copies it into a\n"
    << "// controller's RAM: controller.load_prepared(prepared) after fill(prepared).\n"
    << "#pragma once\n\n#include \"incontact/prepared_model.hpp\"\n\n"
    << "namespace incontact::exported::" << rq.name << " {\n\n"
    << "using Spec = incontact::SkillSpec<" << scalar_name << ", " << N << ", " << capacity << ", " << F
    << ">;\n\n"
    << data.str() << "\n"
    << "inline void fill(incontact::PreparedModel<Spec>& p) {\n"
    << fill.str() << "}\n\n"
    << "}  // namespace incontact::exported::" << rq.name << "\n";

  std::ofstream out(rq.out_path, std::ios::binary);
  out << h.str();
  out.close();
  if (!out) {
    result.message = "cannot write " + rq.out_path;
    return result;
  }
  result.status = ExportResult::Status::ok;
  result.scalar = scalar_name;
  result.states = N;
  result.t_max = model->t_max;
  result.capacity = capacity;
  result.force_dim = F;
  return result;
}

}  // namespace model_export
}  // namespace incontact::host

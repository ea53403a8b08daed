// `incontact export --model M --out model.hpp`: the prepared model (PreparedModel, what the
// step reads) as constexpr arrays that a firmware build compiles into flash, and a fill()
// that copies them into a PreparedModel: no parser and no file system on the board
// (docs/porting.md). Values are hex floats of the chosen scalar, computed by the same
// load_model + prepare a desktop run uses, so the firmware's step is bit-identical to the
// loaded model file's on the same platform.
#include <cctype>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "args.hpp"
#include "incontact/model_file.hpp"
#include "incontact/prepared_model.hpp"
#include "any_skill.hpp"
#include "model_io.hpp"

namespace {

using incontact::cli::Args;
using incontact::cli::Command;
using incontact::cli::usage_error;

extern const Command& self();

std::string literal(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%af", static_cast<double>(v));
  return buf;
}
std::string literal(double v) {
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
void write_members(const incontact::PreparedModel<Spec>& p, int capacity, Writer& w) {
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
  w.matrix("contact_probability", p.contact_probability);
  w.matrix("stiffness_min", p.stiffness_min);
  w.matrix("stiffness_max", p.stiffness_max);
  w.matrix("damping", p.damping);
  w.matrix("hemisphere", p.hemisphere);
}

struct Request {
  std::string model_path, out_path, name, text;
  bool single = true;  // float, else double
  int capacity = 0;    // 0: the model's t_max
};

// Loads and prepares the file with Spec's Scalar (the path a desktop run takes) and writes
// the header for SkillSpec<Scalar, N, capacity, F>.
template <class Spec>
int export_spec(const Request& rq, const char* scalar_name) {
  using Scalar = typename Spec::Scalar;
  auto model = std::make_unique<incontact::Model<Spec>>();
  std::string error;
  if (!incontact::cli::parse_model_file(rq.model_path, rq.text, *model, error)) {
    std::fprintf(stderr, "incontact export: %s\n", error.c_str());
    return 1;
  }
  auto prepared = std::make_unique<incontact::PreparedModel<Spec>>();
  const incontact::ModelCheck check = incontact::prepare(*model, *prepared);
  if (!check.ok()) {
    std::fprintf(stderr, "incontact export: %s: %s (index %d)\n", rq.model_path.c_str(),
                 incontact::to_string(check.error), check.index);
    return 1;
  }
  const int capacity = rq.capacity > 0 ? rq.capacity : model->t_max;
  if (capacity < model->t_max || capacity > Spec::TMax) {
    return usage_error(self(), "--capacity must be " + std::to_string(model->t_max) + ".." +
                                   std::to_string(Spec::TMax) + " for this model");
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
    std::fprintf(stderr, "incontact export: cannot write %s\n", rq.out_path.c_str());
    return 1;
  }
  std::printf("exported %s (%s, %d states, t_max %d, capacity %d, force_dim %d) to %s\n",
              rq.model_path.c_str(), scalar_name, N, model->t_max, capacity, F, rq.out_path.c_str());
  return 0;
}

// Compile-time N from the file's shape, with the host tools' duration capacity
// (any_skill.hpp): fn receives SkillSpec<double, N, capacity, 3>. Three force axes only (the
// paper's model): every (N, F, Scalar) costs a load_model + prepare instantiation here.
template <class Fn, int... Ns>
bool dispatch_states(int states, Fn& fn, std::integer_sequence<int, Ns...>) {
  bool found = false;
  ((states == Ns + 1
        ? (fn(incontact::SkillSpec<double, Ns + 1, incontact::cli::duration_capacity(Ns + 1), 3>{}), found = true)
        : false),
   ...);
  return found;
}

template <class Fn>
bool with_spec(const incontact::ModelShape& shape, Fn&& fn) {
  constexpr int kMax = incontact::cli::kMaxStates;
  if (shape.states < 1 || shape.states > kMax || shape.force_dim != 3) return false;
  return dispatch_states(static_cast<int>(shape.states), fn, std::make_integer_sequence<int, kMax>{});
}

bool valid_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

std::string name_from_path(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
  stem = stem.substr(0, stem.find('.'));
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  if (stem.empty() || std::isdigit(static_cast<unsigned char>(stem[0]))) stem = "model_" + stem;
  return stem;
}

int run(int argc, char** argv) {
  Args args;
  if (!args.parse(self(), argc, argv,
                  {{"model", true}, {"out", true}, {"scalar", true}, {"name", true}, {"capacity", true}})) {
    return incontact::cli::kExitUsage;
  }
  if (args.help()) return 0;
  if (!args.require(self(), "model") || !args.require(self(), "out")) return incontact::cli::kExitUsage;
  Request rq;
  rq.model_path = args.get("model");
  rq.out_path = args.get("out");
  rq.name = args.get("name", name_from_path(rq.out_path));
  if (!valid_identifier(rq.name)) return usage_error(self(), "--name '" + rq.name + "' is not a C++ identifier");
  const std::string scalar = args.get("scalar", "float");
  if (scalar != "float" && scalar != "double") return usage_error(self(), "--scalar must be float or double");
  rq.single = scalar == "float";
  long capacity = 0;
  if (!args.get_int(self(), "capacity", 0, capacity)) return incontact::cli::kExitUsage;
  if (capacity < 0) return usage_error(self(), "--capacity must be positive");
  rq.capacity = static_cast<int>(capacity);

  std::string error;
  incontact::ModelShape shape;
  if (!incontact::cli::read_text_file(rq.model_path, rq.text, error) ||
      !incontact::cli::read_model_shape(rq.model_path, rq.text, shape, error)) {
    std::fprintf(stderr, "incontact export: %s\n", error.c_str());
    return 1;
  }
  int rc = 1;
  const bool supported = with_spec(shape, [&](auto wide) {
    using Wide = decltype(wide);
    using Single = incontact::SkillSpec<float, Wide::N, Wide::TMax, Wide::ForceDim>;
    rc = rq.single ? export_spec<Single>(rq, "float") : export_spec<Wide>(rq, "double");
  });
  if (!supported) {
    std::fprintf(stderr, "incontact export: %s: %ld states, force dimension %ld: export supports 1..%d states, force dimension 3\n",
                 rq.model_path.c_str(), shape.states, shape.force_dim, incontact::cli::kMaxStates);
    return 1;
  }
  return rc;
}

}  // namespace

extern const incontact::cli::Command incontact_cmd_export = {
    "export", "write a model as constexpr data for a firmware build (no parser on the board)",
    "usage: incontact export --model FILE --out HEADER [options]\n"
    "  --model FILE      model file to export (docs/model-format.md)\n"
    "  --out HEADER      C++ header to write\n"
    "  --scalar S        float (default) or double: the firmware's Scalar\n"
    "  --name ID         namespace incontact::exported::ID (default: the header's file stem)\n"
    "  --capacity T      duration capacity TMax of the emitted Spec (default: the model's t_max)\n"
    "The header defines incontact::exported::ID::Spec and fill(PreparedModel<Spec>&).\n",
    run};

namespace {
const Command& self() { return incontact_cmd_export; }
}  // namespace

// `incontact export --model M --out model.hpp`: the prepared model (PreparedModel, what the
// step reads) as constexpr arrays that a firmware build compiles into flash, and a fill()
// that copies them into a PreparedModel: no parser and no file system on the board
// (docs/porting.md). Values are hex floats of the chosen scalar, computed by the same
// load_model + prepare a desktop run uses, so the firmware's step is bit-identical to the
// loaded model file's on the same platform.
#include <cctype>
#include <cstdio>
#include <string>

#include "args.hpp"
#include "model_export.hpp"

namespace {

using incontact::cli::Args;
using incontact::cli::Command;
using incontact::cli::usage_error;

extern const Command& self();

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
  incontact::cli::ExportRequest rq;
  rq.command = &self();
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
  if (shape.states < 1 || shape.states > incontact::cli::kMaxStates || shape.force_dim != 3) {
    std::fprintf(stderr, "incontact export: %s: %ld states, force dimension %ld: export supports 1..%d states, force dimension 3\n",
                 rq.model_path.c_str(), shape.states, shape.force_dim, incontact::cli::kMaxStates);
    return 1;
  }
  return incontact::cli::export_model(static_cast<int>(shape.states), rq);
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

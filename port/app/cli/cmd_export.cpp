// `incontact export --model M --out model.hpp`: the prepared model (PreparedModel, what the
// step reads) as constexpr arrays that a firmware build compiles into flash, and a fill()
// that copies them into a PreparedModel: no parser and no file system on the board
// (docs/porting.md). Values are hex floats of the chosen scalar, computed by the same
// load_model + prepare a desktop run uses, so the firmware's step is bit-identical to the
// loaded model file's on the same platform.
#include <cstdio>
#include <string>

#include "incontact/app/command_file.hpp"
#include "incontact/host/model_export.hpp"

extern const incontact::app::Command incontact_cmd_export;

namespace {

const Command& self() { return incontact_cmd_export; }

using incontact::host::ExportResult;

int run(int argc, char** argv) {
  Args args;
  if (!args.parse(self(), argc, argv,
                  {{"model", true}, {"out", true}, {"scalar", true}, {"name", true}, {"capacity", true}})) {
    return incontact::app::kExitUsage;
  }
  if (args.help()) return 0;
  if (!args.require(self(), "model") || !args.require(self(), "out")) return incontact::app::kExitUsage;
  incontact::host::ExportRequest rq;
  rq.model_path = args.get("model");
  rq.out_path = args.get("out");
  rq.name = args.get("name", incontact::host::export_name_from_path(rq.out_path));
  if (!incontact::host::valid_export_name(rq.name)) return usage_error(self(), "--name '" + rq.name + "' is not a C++ identifier");
  const std::string scalar = args.get("scalar", "float");
  if (scalar != "float" && scalar != "double") return usage_error(self(), "--scalar must be float or double");
  rq.single = scalar == "float";
  long capacity = 0;
  if (!args.get_int(self(), "capacity", 0, capacity)) return incontact::app::kExitUsage;
  if (capacity < 0) return usage_error(self(), "--capacity must be positive");
  rq.capacity = static_cast<int>(capacity);

  const ExportResult r = incontact::host::export_model(rq);
  if (r.status == ExportResult::Status::bad_request) return usage_error(self(), r.message);
  if (r.status != ExportResult::Status::ok) {
    std::fprintf(stderr, "incontact export: %s\n", r.message.c_str());
    return 1;
  }
  std::printf("exported %s (%s, %d states, t_max %d, capacity %d, force_dim %d) to %s\n", rq.model_path.c_str(),
              r.scalar, r.states, r.t_max, r.capacity, r.force_dim, rq.out_path.c_str());
  return 0;
}

}  // namespace

extern const incontact::app::Command incontact_cmd_export = {
    "export", "write a model as constexpr data for a firmware build (no parser on the board)",
    "usage: incontact export --model FILE --out HEADER [options]\n"
    "  --model FILE      model file to export (docs/model-format.md)\n"
    "  --out HEADER      C++ header to write\n"
    "  --scalar S        float (default) or double: the firmware's Scalar\n"
    "  --name ID         namespace incontact::exported::ID (default: the header's file stem)\n"
    "  --capacity T      duration capacity TMax of the emitted Spec (default: the model's t_max)\n"
    "The header defines incontact::exported::ID::Spec and fill(PreparedModel<Spec>&).\n",
    run};

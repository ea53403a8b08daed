#include "incontact/host/model_export.hpp"

#include "incontact/host/any_skill.hpp"
#include "incontact/host/model_io.hpp"
#include "model_export_table.inc"  // generated: export_model_N declarations and kExporters

namespace incontact::host {

ExportResult export_model(const ExportRequest& rq) {
  ExportResult result;
  std::string text;
  ModelShape shape;
  if (!read_text_file(rq.model_path, text, result.message) ||
      !read_model_shape(rq.model_path, text, shape, result.message)) {
    return result;
  }
  if (shape.states < 1 || shape.states > kMaxStates || shape.force_dim != 3) {
    result.message = rq.model_path + ": " + std::to_string(shape.states) + " states, force dimension " +
                     std::to_string(shape.force_dim) + ": export supports 1.." + std::to_string(kMaxStates) +
                     " states, force dimension 3";
    return result;
  }
  if (kExporters[shape.states - 1] == nullptr) {
    result.message = rq.model_path + ": " + std::to_string(shape.states) + " states: this build exports models of " +
                     kExportStates + " states (INCONTACT_SKILL_STATES)";
    return result;
  }
  return kExporters[shape.states - 1](rq, text);
}

}  // namespace incontact::host

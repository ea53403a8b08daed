#include "model_export.hpp"

#include "model_export_table.inc"  // generated: export_model_N declarations and kExporters

namespace incontact::cli {

int export_model(int states, const ExportRequest& rq) {
  if (states < 1 || states > kMaxStates) return 1;
  return kExporters[states - 1](rq);
}

}  // namespace incontact::cli

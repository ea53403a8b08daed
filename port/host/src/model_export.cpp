#include "incontact/host/model_export.hpp"

#include <cctype>

#include "incontact/host/any_skill.hpp"
#include "incontact/host/model_io.hpp"
#include "model_export_table.inc"  // generated: export_model_N declarations and kExporters

namespace incontact::host {

ExportResult export_model(const ExportRequest& rq) {
  ExportResult result;
  std::string text = rq.model_text;
  ModelShape shape;
  if ((text.empty() && !read_text_file(rq.model_path, text, result.message)) ||
      !read_model_shape(rq.model_path, text, shape, result.message)) {
    return result;
  }
  if (shape.states < 1 || shape.states > kMaxStates || (shape.force_dim != 3 && shape.force_dim != 6)) {
    result.message = rq.model_path + ": " + std::to_string(shape.states) + " states, force dimension " +
                     std::to_string(shape.force_dim) + ": export supports 1.." + std::to_string(kMaxStates) +
                     " states, force dimension 3 or 6";
    return result;
  }
  const auto exporter = kExporters[shape.force_dim == 6 ? 1 : 0][shape.states - 1];
  if (exporter == nullptr) {
    result.message = rq.model_path + ": " + std::to_string(shape.states) + " states, force dimension " +
                     std::to_string(shape.force_dim) + ": this build exports " + kExportShapes +
                     " (INCONTACT_SKILL_STATES, INCONTACT_SKILL_FORCE_DIMS)";
    return result;
  }
  return exporter(rq, text);
}

bool valid_export_name(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

std::string export_name_from_path(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
  stem = stem.substr(0, stem.find('.'));
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  if (stem.empty() || std::isdigit(static_cast<unsigned char>(stem[0]))) stem = "model_" + stem;
  return stem;
}

}  // namespace incontact::host

// `incontact export`'s writer: a loaded and prepared model as a C++ header of constexpr arrays
// that a firmware build compiles into flash (docs/porting.md). Each (force axes, states, scalar)
// is instantiated once, in generated units of their own (model_export.cpp.in), so that they
// compile beside the rest of the build.
#pragma once

#include <string>

namespace incontact::host {

struct ExportRequest {
  std::string model_path, out_path;
  std::string model_text;  // non-empty: the model itself (model_path then only names it in messages)
  std::string name;    // namespace incontact::exported::NAME
  bool single = true;  // float, else double
  int capacity = 0;    // 0: the model's t_max
};

struct ExportResult {
  enum class Status { ok, bad_request, failed };
  Status status = Status::failed;
  // bad_request: what is wrong with the request (e.g. the capacity); failed: "PATH: ...".
  std::string message;
  const char* scalar = "";
  int states = 0, t_max = 0, capacity = 0, force_dim = 0;
};

// Reads the model file (1..kMaxStates states, three or six force axes: every (F, N, Scalar)
// costs a load_model + prepare instantiation), loads and prepares it with the request's scalar
// (the path a desktop run takes) and writes the header for SkillSpec<Scalar, N, capacity, F>.
ExportResult export_model(const ExportRequest& request);

// The default namespace name of a header path: its stem, non-alphanumerics as '_'.
std::string export_name_from_path(const std::string& path);
// A C++ identifier: letters, digits and '_', not starting with a digit.
bool valid_export_name(const std::string& name);

}  // namespace incontact::host

// Reading model files from disk for host tools: errors prefixed with the file's path.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "incontact/model_file.hpp"

namespace incontact::host {

inline bool read_text_file(const std::string& path, std::string& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

inline bool read_model_shape(const std::string& path, const std::string& text, ModelShape& shape,
                             std::string& error) {
  ModelFileError err;
  if (peek_model_shape(text.data(), text.size(), shape, err)) return true;
  error = path + ": " + err.message;
  return false;
}

template <class Spec>
bool parse_model_file(const std::string& path, const std::string& text, Model<Spec>& model, std::string& error) {
  ModelFileError err;
  if (load_model(text.data(), text.size(), model, err)) return true;
  error = path + ": " + err.message;
  return false;
}

}  // namespace incontact::host

// Table entries (each with a `const char* name`) picked by a comma-separated list of names, as
// `incontact experiment` takes --variants, --conditions and --faults.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace incontact::experiment {

// The entries named in `list`, in its order; false with "--OPTION: no WHAT 'NAME' (the names)".
template <class T>
bool select_named(const std::string& list, const T* table, std::size_t count, const char* option, const char* what,
                  std::vector<const T*>& out, std::string& error) {
  out.clear();
  const std::string rest = list + ",";
  for (std::size_t at = 0; at < rest.size();) {
    const std::size_t comma = rest.find(',', at);
    const std::string word = rest.substr(at, comma - at);
    at = comma + 1;
    const T* found = nullptr;
    for (std::size_t k = 0; k < count; ++k)
      if (word == table[k].name) found = &table[k];
    if (found == nullptr) {
      error = std::string("--") + option + ": no " + what + " '" + word + "' (";
      for (std::size_t k = 0; k < count; ++k) error += std::string(k ? " " : "") + table[k].name;
      error += ")";
      return false;
    }
    out.push_back(found);
  }
  return true;
}

}  // namespace incontact::experiment

#include "syncopt/optim/backend.hpp"

#include <algorithm>
#include <stdexcept>

#include "syncopt/optim/ipopt_backend.hpp"
#include "syncopt/optim/nlopt_backend.hpp"

namespace syncopt::optim {

const std::vector<BackendInfo>& backends() {
  static const std::vector<BackendInfo> table = {describe_nlopt(), describe_ipopt()};
  return table;
}

const BackendInfo& info_of(Backend b) {
  for (const BackendInfo& info : backends())
    if (info.id == b) return info;
  throw std::logic_error("back end without a row in optim/backends.cpp");
}

bool offers_algorithm(const BackendInfo& b, std::string_view name) {
  return name.empty() || std::find(b.algorithms.begin(), b.algorithms.end(), name) != b.algorithms.end();
}

std::string_view resolved_algorithm(const BackendInfo& b, std::string_view name) {
  if (!name.empty()) return name;
  return b.algorithms.empty() ? std::string_view() : b.algorithms.front();
}

const BackendInfo* backend_with(bool BackendCapabilities::*capability) {
  for (const BackendInfo& b : backends())
    if (b.can.*capability) return &b;
  return nullptr;
}

std::vector<std::string> backend_names() {
  std::vector<std::string> out;
  for (const BackendInfo& b : backends()) out.emplace_back(b.name);
  return out;
}

} // namespace syncopt::optim

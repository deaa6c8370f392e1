#include "syncopt/optim/backend.hpp"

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

std::vector<std::string> backend_names() {
  std::vector<std::string> out;
  for (const BackendInfo& b : backends()) out.emplace_back(b.name);
  return out;
}

} // namespace syncopt::optim

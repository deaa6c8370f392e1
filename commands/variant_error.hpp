#pragma once
// A batch's item the case refuses (a sweep's value, a batch's variant): the case's error and the
// item's position, so that each front end names it in its words (--values' 3rd, values[2]).

#include <cstddef>

#include "syncopt/cases/case_loader.hpp"

namespace syncopt::commands {

class VariantError : public cases::CaseError {
 public:
  VariantError(const cases::CaseError& e, std::size_t index) : cases::CaseError(e), index(index) {}
  std::size_t index;
};

} // namespace syncopt::commands

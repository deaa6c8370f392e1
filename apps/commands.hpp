#pragma once
// One function per subcommand. Each returns an ExitCode and throws cases::CaseError for bad input.

#include "apps/cli_common.hpp"

namespace syncopt::apps {

/// `syncopt case check [FILE]`: validate and print the resolved case with units.
int run_case_check(const CommonOptions& options);

} // namespace syncopt::apps

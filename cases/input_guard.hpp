#pragma once
// Bounds on untrusted case text before the TOML parser sees it: the file must be a regular
// file of at most 16 MiB (a FIFO or /dev/zero would be read without end), and no line may nest
// keys, arrays or inline tables deeper than 64 levels (toml++ recurses on them; 50,000 levels
// overflow the stack). Our schema nests three levels.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace syncopt::cases {

inline constexpr std::size_t kMaxCaseBytes = std::size_t{16} << 20;
inline constexpr int kMaxNesting = 64;

/// The file's text, or a message naming why it cannot be a case file (missing, a directory,
/// not a regular file, too large, unreadable).
struct FileText {
  std::string text;
  std::string problem; ///< empty when the text was read
};
FileText read_case_text(const std::filesystem::path& path);

/// Where the text nests deeper than kMaxNesting: "line N: ..."; nullopt when it does not.
std::optional<std::string> nesting_problem(std::string_view text);

} // namespace syncopt::cases

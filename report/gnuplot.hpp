#pragma once
// gnuplot, run as a child process without a shell (arguments as an array), in a temporary
// directory that is removed afterwards and on interruption. No user text reaches a script
// except through gnuplot_quote().

#include <string>
#include <string_view>
#include <vector>

namespace syncopt::report {

/// A file a gnuplot script wrote ("sleeve_displacement.svg").
struct Figure {
  std::string name;
  std::string content;
};

/// `text` as a gnuplot single-quoted string literal: quotes doubled, control characters
/// (a newline would end the command) replaced by spaces. Nothing in it is interpreted.
std::string gnuplot_quote(std::string_view text);

/// Runs `script` with `data` saved as `data_name` beside it and returns the named outputs.
/// Without gnuplot on PATH: no figures and a warning on stderr; a gnuplot that fails: no
/// figures and a warning naming its exit status and the end of its log.
std::vector<Figure> run_gnuplot(const std::string& script, const std::string& data_name, const std::string& data,
                                const std::vector<std::string>& outputs);

} // namespace syncopt::report

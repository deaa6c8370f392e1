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

/// The page of a figure in pixels; every figure's text is sized for it (one font for all figures).
struct Canvas {
  int width_px = 800;
  int height_px = 500;
};

/// `set terminal` ("svg" or "png") on `canvas` with the one font of every figure, and
/// `set output 'stem.ext'`.
std::string begin_figure(std::string_view stem, std::string_view ext, Canvas canvas);

/// Lines of at most `chars` characters broken at spaces; a longer word stays whole on its line.
std::vector<std::string> wrap_words(std::string_view text, std::size_t chars);

/// `set title` with `title` broken into lines that fit the canvas's width: every figure's whole
/// title shows, on the page and on a slide (a gnuplot string expression, quoted). gnuplot centres
/// it over the plot area, which starts `plot_left_px` in.
std::string title_command(std::string_view title, Canvas canvas, double plot_left_px = 60);

/// The legend of every single-plot figure: below the plot area, centred, in rows, so it neither
/// covers data nor narrows the plot.
inline constexpr std::string_view kKeyBelow = "set key outside below center horizontal Left reverse samplen 2 height 1 font ',9'\n";

/// A gnuplot SVG's hypertext labels (`with labels hypertext`, which want gnuplot's mouse script)
/// as plain SVG `<title>`s: a browser shows each as the tooltip of its point with no script.
std::string hypertext_as_titles(const std::string& svg);

/// A gnuplot plot element that carries each point's values as its tooltip (column 3 of `using`
/// the text): `with labels hypertext point pt PT ps PS lc rgb COLOUR notitle`.
inline std::string hypertext_points(const std::string& source_and_using, int point_type, double point_size, const std::string& colour) {
  return source_and_using + " with labels hypertext point pt " + std::to_string(point_type) + " ps " + std::to_string(point_size) +
         " lc rgb '" + colour + "' notitle";
}

/// Runs `script` with `data` saved as `data_name` beside it and returns the named outputs.
/// Every SVG output has its hypertext turned into `<title>`s (hypertext_as_titles).
/// Without gnuplot on PATH: no figures and a warning on stderr; a gnuplot that fails: no
/// figures and a warning naming its exit status and the end of its log.
std::vector<Figure> run_gnuplot(const std::string& script, const std::string& data_name, const std::string& data,
                                const std::vector<std::string>& outputs);

} // namespace syncopt::report

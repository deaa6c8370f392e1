#include "syncopt/optim/evaluation_log.hpp"
#include "syncopt/common/input_error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace syncopt::optim {

namespace {

constexpr const char* kHeader = "# syncopt evaluations 1: start n x[n] objective m margins[m] ok error (C99 hexadecimal floats)";

std::string hex(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

// The error text on one line: it is the rest of the line.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

} // namespace

std::string evaluations_text(const std::vector<Evaluation>& evaluations) {
  std::string out = std::string(kHeader) + "\n";
  for (const Evaluation& e : evaluations) {
    out += std::to_string(e.start) + " " + std::to_string(e.x.size());
    for (double x : e.x) out += " " + hex(x);
    out += " " + hex(e.values.objective) + " " + std::to_string(e.values.constraints.size());
    for (double c : e.values.constraints) out += " " + hex(c);
    out += std::string(e.values.ok ? " 1" : " 0") + (e.values.error.empty() ? "" : " " + one_line(e.values.error)) + "\n";
  }
  return out;
}

std::vector<Evaluation> evaluations_from_text(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  std::vector<Evaluation> out;
  int number = 0;
  auto refuse = [&](const std::string& why) {
    throw common::InputError("", what + ":" + std::to_string(number) + ": " + why + "; not a file syncopt wrote (start afresh without resuming)");
  };
  if (!std::getline(in, line) || line != kHeader) {
    number = 1;
    refuse("the first line is not syncopt's evaluations header");
  }
  number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (in.eof() && !text.empty() && text.back() != '\n') break; // cut short while written: left out
    std::istringstream row(line);
    auto whole = [&](const char* name, long low, long high) {
      long v = -1;
      if (!(row >> v) || v < low || v > high) refuse(std::string("no ") + name + " in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
      return v;
    };
    auto number_field = [&] {
      std::string word;
      char* end = nullptr;
      if (!(row >> word)) refuse("a number is missing");
      const double v = std::strtod(word.c_str(), &end);
      if (end != word.c_str() + word.size()) refuse("'" + word + "' is not a number");
      return v;
    };
    Evaluation e;
    e.start = static_cast<int>(whole("start", 0, 1000));
    const long n = whole("variable count", 1, 64);
    for (long i = 0; i < n; ++i) e.x.push_back(number_field());
    e.values.objective = number_field();
    const long m = whole("margin count", 0, 1000);
    for (long i = 0; i < m; ++i) e.values.constraints.push_back(number_field());
    e.values.ok = whole("ok flag", 0, 1) == 1;
    std::getline(row >> std::ws, e.values.error);
    for (double x : e.x)
      if (!std::isfinite(x)) refuse("a variable is not finite");
    out.push_back(std::move(e));
  }
  return out;
}

EvaluationReplay::EvaluationReplay(const std::vector<Evaluation>& evaluations) {
  for (const Evaluation& e : evaluations) values_.emplace(e.x, e.values); // the first of a repeated point
}

const PointValues* EvaluationReplay::find(const std::vector<double>& x) const {
  const auto it = values_.find(x);
  return it == values_.end() ? nullptr : &it->second;
}

} // namespace syncopt::optim

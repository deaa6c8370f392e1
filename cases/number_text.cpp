#include "syncopt/cases/number_text.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace syncopt::cases {

namespace {

std::string range_text(const NumberRule& rule) {
  std::ostringstream os;
  os << "[" << rule.min << ", " << rule.max << "]" << (*rule.unit ? " " : "") << rule.unit;
  return os.str();
}

} // namespace

std::string check_number(const std::string& option, const std::string& text, const NumberRule& rule, double* out) {
  const std::string accepted = "; accepted a finite number in " + range_text(rule);
  const std::string who = option.empty() ? "" : option + ": ";
  if (text.empty()) return who + "empty value" + accepted;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return who + "'" + text + "' is not a number" + accepted;
  // ERANGE also flags an underflow (1e-320, a subnormal or zero): a finite number, judged by its range.
  const bool overflow = errno == ERANGE && std::abs(value) > 1;
  if (!std::isfinite(value) || overflow) return who + "'" + text + "' is not a finite number" + accepted;
  if (value < rule.min || value > rule.max) return who + text + " is outside the accepted range " + range_text(rule);
  if (out) *out = value;
  return "";
}

std::string check_whole_number(const std::string& option, const std::string& text, std::uint64_t min, std::uint64_t max,
                               std::uint64_t* out) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  const std::string accepted = "; accepted a whole number in " + range;
  const std::string who = option.empty() ? "" : option + ": ";
  if (text.empty()) return who + "empty value" + accepted;
  if (text.find_first_not_of("0123456789") != std::string::npos) return who + "'" + text + "' is not a whole number" + accepted;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE || value < min || value > max) return who + text + " is outside the accepted range " + range;
  if (out) *out = value;
  return "";
}

std::string split_list(const std::string& option, const std::string& text, std::vector<std::string>* out) {
  // Capped before a single element is copied: memory and run time grow with the list.
  const std::size_t count = 1 + static_cast<std::size_t>(std::count(text.begin(), text.end(), ','));
  if (count > kMaxListElements)
    return (option.empty() ? "" : option + ": ") + "a list of " + std::to_string(count) + " values; accepted at most " +
           std::to_string(kMaxListElements);
  std::vector<std::string> items;
  std::size_t start = 0;
  for (int element = 1;; ++element) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (items.back().empty())
      return (option.empty() ? "" : option + ": ") + "element " + std::to_string(element) + " of '" + text +
             "' is empty; separate the values by single commas";
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out) *out = std::move(items);
  return "";
}

std::string check_number_list(const std::string& option, const std::string& text, const NumberRule& rule,
                              std::vector<double>* out) {
  std::vector<std::string> items;
  if (std::string why = split_list(option, text, &items); !why.empty()) return why;
  std::vector<double> values;
  for (std::size_t i = 0; i < items.size(); ++i) {
    double value = 0;
    if (std::string why = check_number("", items[i], rule, &value); !why.empty())
      return (option.empty() ? "" : option + ": ") + "element " + std::to_string(i + 1) + ": " + why;
    if (value == 0) value = 0; // -0 is 0
    for (std::size_t j = 0; j < values.size(); ++j)
      if (values[j] == value)
        return (option.empty() ? "" : option + ": ") + "element " + std::to_string(i + 1) + " ('" + items[i] + "') repeats element " +
               std::to_string(j + 1) + " ('" + items[j] + "'); give each value once";
    values.push_back(value);
  }
  if (out) *out = std::move(values);
  return "";
}

} // namespace syncopt::cases

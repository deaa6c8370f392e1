#pragma once
// Input a caller gave that the library refuses: an option's value, a word, the text of a file it
// was pointed at. The library names the option as its options do ("vary", "fit", "objective");
// each front end names it in its words (--vary, vary=) and says which item it refuses. Exit 2 on
// the command line; any other std::invalid_argument out of the library is a bug (exit 3).

#include <stdexcept>
#include <string>

namespace syncopt::common {

class InputError : public std::invalid_argument {
 public:
  /// `field`: the option (empty: the message says itself what it is about); `item`: the text of
  /// the option refused ("cone.friction_dynamic=normal:-1"), empty when it is the whole option.
  InputError(std::string field, std::string why, std::string item = {})
      : std::invalid_argument(said(field, item, why)), field_(std::move(field)), item_(std::move(item)), why_(std::move(why)) {}

  const std::string& field() const { return field_; }
  const std::string& item() const { return item_; }
  const std::string& why() const { return why_; } ///< without the field and the item

  /// The message with the field as `name` calls it: "name item: why" ("--vary k=normal:-1: ...").
  std::string said_as(const std::string& name) const { return said(name, item_, why_); }

 private:
  static std::string said(const std::string& name, const std::string& item, const std::string& why) {
    std::string out = name;
    if (!item.empty()) out += (out.empty() ? "" : " ") + item;
    return out.empty() ? why : out + ": " + why;
  }
  std::string field_, item_, why_;
};

} // namespace syncopt::common

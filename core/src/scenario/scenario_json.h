#pragma once
// Path-aware access to a parsed JSON document, so every validation failure of the scenario
// reader names the field it is about. Private to the core: nlohmann::json never reaches the
// public headers.

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "redlab/text/message_text.h"
#include "redlab/text/number_format.h"

namespace redlab::scenario_detail {

using Json = nlohmann::json;

/// No number in a scenario may be larger in magnitude (the CLI's flags share the limit).
inline constexpr double kLargestMagnitude = kLargestInputMagnitude;

/// The deepest nesting of arrays and objects a document may have. A scenario needs six levels
/// (compare[0].tasks[0].weights); the cap keeps a hostile file of a million '[' from costing a
/// million-frame field path in its error message.
inline constexpr std::size_t kMaxNesting = 32;

/// Parses `text` as strict JSON (no comments). Syntax errors become a ScenarioError with line
/// and column; a key given twice in one object is an error too, since JSON parsers silently
/// keep only one of them and a typo-hunting format should not. Nesting deeper than kMaxNesting
/// is an error with the position of the first bracket too many.
Json parseDocument(const std::string& text, const std::string& source);

/// A value inside the document plus its path ("arm.joints[2].limits.lower").
class Field {
 public:
  Field(const Json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return *source_; }

  /// Throws ScenarioError for this field.
  [[noreturn]] void fail(const std::string& problem) const;

  // Objects.
  void requireObject() const;
  /// Rejects every key not in `allowed`, suggesting the closest allowed one.
  void allowOnly(std::initializer_list<const char*> allowed) const;
  /// As above, for a list of keys built at run time (the method's, from the catalogue).
  void allowOnly(const std::vector<const char*>& allowed) const;
  /// A present member whose value is not null.
  bool has(const char* key) const;
  /// The member, which must be present; fails with the member's path otherwise.
  Field member(const char* key) const;
  /// The member if present (a JSON null counts as absent).
  std::optional<Field> optionalMember(const char* key) const;
  /// The path a member would have, for messages about absent fields.
  std::string memberPath(const char* key) const;

  // Arrays.
  /// The elements, after checking this is an array of minSize..maxSize entries. `entries`
  /// says what they are ("one per joint") in the message about a wrong count.
  std::vector<Field> elements(std::size_t minSize, std::size_t maxSize,
                              const std::string& entries = "") const;

  // Scalars. Every number must be finite (1e999 parses as infinity and is rejected) and at
  // most kLargestMagnitude in magnitude.
  double number() const;
  double numberAtLeast(double lower) const;                   ///< >= lower
  double numberAbove(double lower) const;                     ///< > lower
  long long integer(long long lower, long long upper) const;  ///< A whole number in range.
  std::string string() const;
  bool isNull() const { return value_->is_null(); }

  /// An array of exactly `size` finite numbers; `entries` as for elements().
  Eigen::VectorXd vector(int size, const std::string& entries = "") const;
  /// As vector(), with every entry >= lower (or > lower when `strict`).
  Eigen::VectorXd vectorAtLeast(int size, double lower, bool strict,
                                const std::string& entries = "") const;

 private:
  const Json* value_;
  std::string path_;
  const std::string* source_;
};

/// A JSON number as the file gave it, as near as the parsed value allows: an integer with all
/// its digits (10000001, not 1e+07), anything else in the shortest form that reads back to the
/// same double.
std::string formatGiven(const Json& value);

/// "an object", "a string", ... for messages about a value of the wrong type.
std::string describeType(const Json& value);

/// A key (or a token of the text) as it may appear in a message: control characters escaped,
/// long ones shortened in the middle.
std::string printableKey(const std::string& key);

}  // namespace redlab::scenario_detail

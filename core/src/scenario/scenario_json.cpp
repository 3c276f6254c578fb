#include "scenario/scenario_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

#include "redlab/scenario/scenario.h"
#include "redlab/text/printable_text.h"

namespace redlab::scenario_detail {

namespace {

// 1-based line and column of the 0-based byte offset `offset` in `text`.
std::pair<int, int> lineAndColumn(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return {line, static_cast<int>(offset - lineStart) + 1};
}

// nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 2:
// syntax error while parsing value - ..."; the prefix repeats what the ScenarioError already
// says, so only the part after the position is kept.
// The parser quotes the token it stopped at, which may be a whole long string: keep the
// message readable.
std::string parserProblem(const std::string& what) {
  constexpr std::size_t kLongest = 140;
  const std::size_t column = what.find("column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  const std::size_t bracket = what.find("] ");
  std::string problem = colon != std::string::npos     ? what.substr(colon + 2)
                        : bracket != std::string::npos ? what.substr(bracket + 2)
                                                       : what;
  return elideMiddle(problem, kLongest);
}

// A SAX pass over the text before the DOM is built. It keeps the path of the value being read,
// so a syntax error (its hook is the only place that knows the position) and a key given twice
// in one object can both be reported with a field path. JSON parsers silently keep one of two
// equal keys; a typo-hunting format should not.
class DocumentProbe : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t) override { return scalar(); }
  bool number_unsigned(number_unsigned_t) override { return scalar(); }
  bool number_float(number_float_t, const string_t&) override { return scalar(); }
  bool string(string_t&) override { return scalar(); }
  bool binary(binary_t&) override { return scalar(); }
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& key) override {
    Frame& frame = frames_.back();
    frame.key = key;
    frame.keyPending = true;
    if (!frame.keys.insert(key).second && duplicate_.empty())
      duplicate_ = path();
    return true;
  }

  bool parse_error(std::size_t position, const std::string& lastToken,
                   const Json::exception& error) override {
    failed_ = true;
    position_ = position;
    errorPath_ = path();
    // 406 is a number that overflows a double (1e999): say so instead of quoting the parser.
    problem_ = error.id == 406
                   ? "the number " + printableKey(lastToken) + " is too large to represent"
                   : "invalid JSON: " + parserProblem(error.what());
    return false;
  }

  bool failed() const { return failed_; }
  bool tooDeep() const { return tooDeep_; }
  std::size_t position() const { return position_; }
  const std::string& problem() const { return problem_; }
  const std::string& errorPath() const { return errorPath_; }
  const std::string& duplicate() const { return duplicate_; }

 private:
  struct Frame {
    bool isObject{false};
    std::set<std::string> keys{};
    std::string key{};
    bool keyPending{false};  // a key was read and its value is not complete yet
    std::size_t started{0};  // array elements begun so far
  };

  bool scalar() {
    beginValue();
    completeValue();
    return true;
  }

  // Returning false stops the parser; parseDocument() then finds the position itself, since
  // the SAX interface passes one only to parse_error().
  bool open(bool isObject) {
    if (frames_.size() >= kMaxNesting) {
      tooDeep_ = true;
      errorPath_ = path();  // before beginValue(), which would count this element as done
      return false;
    }
    beginValue();
    frames_.push_back(Frame{isObject, {}, {}, false, 0});
    return true;
  }

  bool close() {
    if (!frames_.empty())
      frames_.pop_back();
    completeValue();
    return true;
  }

  void beginValue() {
    if (!frames_.empty() && !frames_.back().isObject)
      ++frames_.back().started;
  }

  void completeValue() {
    if (!frames_.empty() && frames_.back().isObject)
      frames_.back().keyPending = false;
  }

  // Shortened in the middle: the outermost fields say where the trouble starts and the
  // innermost ones where it is.
  std::string path() const {
    constexpr std::size_t kLongestPath = 100;
    std::string out;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& frame = frames_[i];
      const bool innermost = i + 1 == frames_.size();
      if (frame.isObject) {
        if (innermost && !frame.keyPending)
          break;
        out += (out.empty() ? "" : ".") + printableKey(frame.key);
      } else {
        // Outer arrays hold the element begun last; the innermost one is reading the next.
        const std::size_t index = innermost ? frame.started : frame.started - 1;
        out += "[" + std::to_string(index) + "]";
      }
    }
    return elideMiddle(out, kLongestPath);
  }

  std::vector<Frame> frames_;
  bool failed_{false};
  bool tooDeep_{false};
  std::size_t position_{0};
  std::string problem_;
  std::string errorPath_;
  std::string duplicate_;
};

std::string joinKeys(const std::vector<const char*>& keys) {
  std::string list;
  for (const char* key : keys) {
    if (!list.empty())
      list += ", ";
    list += key;
  }
  return list;
}

// The offset of the first '[' or '{' that opens level kMaxNesting + 1. Called only when the
// SAX pass stopped there, so everything before it is valid JSON and strings are well formed.
std::size_t firstTooDeepBracket(const std::string& text) {
  std::size_t depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting)
        return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return text.size();
}

}  // namespace

std::string formatGiven(const Json& value) {
  if (value.is_number_unsigned())
    return std::to_string(value.get<std::uint64_t>());
  if (value.is_number_integer())
    return std::to_string(value.get<std::int64_t>());
  // 1e300 stays short and 0.1 does not become 0.10000000000000001, in any locale.
  return formatShortest(value.get<double>());
}

Json parseDocument(const std::string& text, const std::string& source) {
  // The SAX pass sees every failure with its position, including the number overflow (1e999)
  // that the DOM parser reports as out_of_range without one.
  DocumentProbe probe;
  Json::sax_parse(text, &probe, Json::input_format_t::json, /*strict=*/true,
                  /*ignore_comments=*/false);
  if (probe.failed()) {
    // The position is the 1-based index of the character the parser stopped at.
    const std::size_t offset = probe.position() > 0 ? probe.position() - 1 : 0;
    const auto [line, column] = lineAndColumn(text, offset);
    throw ScenarioError(source, probe.errorPath(), probe.problem(), line, column);
  }
  if (probe.tooDeep()) {
    const auto [line, column] = lineAndColumn(text, firstTooDeepBracket(text));
    throw ScenarioError(source, probe.errorPath(),
                        "arrays and objects are nested more than " + std::to_string(kMaxNesting) +
                            " levels deep; a scenario needs at most 6",
                        line, column);
  }
  if (!probe.duplicate().empty())
    throw ScenarioError(source, probe.duplicate(), "given twice; give each field once");
  return Json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/false);
}

std::string describeType(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::string printableKey(const std::string& key) {
  constexpr std::size_t kLongest = 40;
  // Only the ends survive the shortening, so the middle of a huge key is not even escaped.
  const std::string shown =
      key.size() > 4 * kLongest ? key.substr(0, kLongest) + key.substr(key.size() - kLongest) : key;
  return elideMiddle(printableText(shown, ControlCharacters::Escaped), kLongest);
}

void Field::fail(const std::string& problem) const {
  throw ScenarioError(*source_, path_, problem);
}

void Field::requireObject() const {
  if (!value_->is_object())
    fail("expected an object, got " + describeType(*value_));
}

void Field::allowOnly(std::initializer_list<const char*> allowed) const {
  allowOnly(std::vector<const char*>(allowed));
}

void Field::allowOnly(const std::vector<const char*>& allowed) const {
  requireObject();
  for (const auto& item : value_->items()) {
    const std::string& key = item.key();
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* name) { return key == name; });
    if (known)
      continue;
    std::string hint;
    std::size_t best = 3;  // suggest only close matches
    for (const char* name : allowed) {
      const std::size_t distance = editDistance(key.substr(0, 64), name);
      if (distance < best) {
        best = distance;
        hint = std::string(" (did you mean \"") + name + "\"?)";
      }
    }
    throw ScenarioError(*source_, memberPath(key.c_str()),
                        "unknown field" + hint + "; allowed here: " + joinKeys(allowed));
  }
}

std::string Field::memberPath(const char* key) const {
  const std::string name = printableKey(key);
  return path_.empty() ? name : path_ + "." + name;
}

bool Field::has(const char* key) const {
  requireObject();
  const auto it = value_->find(key);
  return it != value_->end() && !it->is_null();
}

Field Field::member(const char* key) const {
  requireObject();
  const auto it = value_->find(key);
  if (it == value_->end())
    throw ScenarioError(*source_, memberPath(key), "missing (required)");
  return Field(*it, memberPath(key), *source_);
}

std::optional<Field> Field::optionalMember(const char* key) const {
  if (!has(key))
    return std::nullopt;
  return Field(*value_->find(key), memberPath(key), *source_);
}

std::vector<Field> Field::elements(std::size_t minSize, std::size_t maxSize,
                                   const std::string& entries) const {
  if (!value_->is_array())
    fail("expected an array, got " + describeType(*value_));
  const std::size_t size = value_->size();
  if (size < minSize || size > maxSize) {
    std::string expected = minSize == maxSize
                               ? std::to_string(minSize)
                               : std::to_string(minSize) + " to " + std::to_string(maxSize);
    fail("expected " + expected + (maxSize == 1 ? " entry" : " entries") +
         (entries.empty() ? "" : " (" + entries + ")") + ", got " + std::to_string(size));
  }
  std::vector<Field> result;
  result.reserve(size);
  for (std::size_t i = 0; i < size; ++i)
    result.emplace_back((*value_)[i], path_ + "[" + std::to_string(i) + "]", *source_);
  return result;
}

double Field::number() const {
  if (!value_->is_number())
    fail("expected a number, got " + describeType(*value_));
  const double value = value_->get<double>();
  if (!std::isfinite(value))
    fail("the number is too large to represent");
  if (std::abs(value) > kLargestMagnitude)
    fail("the magnitude must be at most " + formatNumber(kLargestMagnitude) + ", got " +
         formatGiven(*value_));
  return value;
}

double Field::numberAtLeast(double lower) const {
  const double value = number();
  if (value < lower)
    fail("must be >= " + formatNumber(lower) + ", got " + formatNumber(value));
  return value;
}

double Field::numberAbove(double lower) const {
  const double value = number();
  if (!(value > lower))
    fail("must be > " + formatNumber(lower) + ", got " + formatNumber(value));
  return value;
}

long long Field::integer(long long lower, long long upper) const {
  const double value = number();
  // Compare as doubles before converting: a huge value must not be cast to an integer.
  if (value != std::floor(value))
    fail("expected a whole number, got " + formatGiven(*value_));
  if (value < static_cast<double>(lower) || value > static_cast<double>(upper))
    fail("must be from " + std::to_string(lower) + " to " + std::to_string(upper) + ", got " +
         formatGiven(*value_));
  return static_cast<long long>(value);
}

std::string Field::string() const {
  if (!value_->is_string())
    fail("expected a string, got " + describeType(*value_));
  return value_->get<std::string>();
}

Eigen::VectorXd Field::vector(int size, const std::string& entries) const {
  const std::vector<Field> items =
      elements(static_cast<std::size_t>(size), static_cast<std::size_t>(size), entries);
  Eigen::VectorXd result(size);
  for (int i = 0; i < size; ++i)
    result[i] = items[static_cast<std::size_t>(i)].number();
  return result;
}

Eigen::VectorXd Field::vectorAtLeast(int size, double lower, bool strict,
                                     const std::string& entries) const {
  const std::vector<Field> items =
      elements(static_cast<std::size_t>(size), static_cast<std::size_t>(size), entries);
  Eigen::VectorXd result(size);
  for (int i = 0; i < size; ++i) {
    const Field& entry = items[static_cast<std::size_t>(i)];
    result[i] = strict ? entry.numberAbove(lower) : entry.numberAtLeast(lower);
  }
  return result;
}

}  // namespace redlab::scenario_detail

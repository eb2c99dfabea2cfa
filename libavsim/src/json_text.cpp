#include "avsim/json_text.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <set>
#include <vector>

namespace avsim {
namespace {

using json = nlohmann::json;

// Walks the document as nlohmann's SAX parser reads it, keeping the JSON path and the keys seen
// in each open object; stops at the first duplicate key or parse error.
class Checker : public json::json_sax_t {
 public:
  Checker() = default;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    levels_.push_back(Level{true, {}, {}, 0});
    return true;
  }
  bool key(string_t& k) override {
    Level& l = levels_.back();
    if (!l.keys.insert(k).second) {
      const std::string where = path(levels_.size() - 1);
      error_ = "key \"" + k + "\" is given twice in " + (where.empty() ? std::string("the top-level object") : where);
      duplicate_ = true;
      return false;
    }
    l.current = k;
    return true;
  }
  bool end_object() override {
    levels_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    levels_.push_back(Level{false, {}, {}, 0});
    return true;
  }
  bool end_array() override {
    levels_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const json::exception& e) override {
    byte_ = position;
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 5: ..."
    std::string what = e.what();
    if (const std::size_t at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    error_ = what;
    return false;
  }

  const std::string& error() const { return error_; }
  bool duplicate() const { return duplicate_; }
  std::size_t byte() const { return byte_; }
  // The JSON path of what the first `depth` open levels are reading ("vsm.port",
  // "vehicles[2].initial"); all levels by default.
  std::string path(std::size_t depth = static_cast<std::size_t>(-1)) const {
    std::string p;
    for (std::size_t i = 0; i < levels_.size() && i < depth; ++i) {
      const Level& l = levels_[i];
      // (built with += : GCC 12 warns falsely (-Wrestrict) about "[" + std::string)
      if (l.object) {
        if (l.keys.empty()) break;
        if (!p.empty()) p += '.';
        p += l.current;
      } else {
        if (l.count == 0) break;
        p += '[';
        p += std::to_string(l.count - 1);
        p += ']';
      }
    }
    return p;
  }

 private:
  struct Level {
    bool object;
    std::set<std::string> keys;
    std::string current;  // the key being read (objects)
    std::size_t count;    // elements started so far (arrays)
  };
  bool value() {
    if (!levels_.empty() && !levels_.back().object) ++levels_.back().count;
    return true;
  }
  std::vector<Level> levels_;
  std::string error_;
  std::size_t byte_ = 0;
  bool duplicate_ = false;
};

// The first byte that cannot be in a JSON text outside a string: a control character other
// than tab, line feed and carriage return. Returns text.size() when there is none. (Inside
// strings the parser itself refuses control characters.)
std::size_t first_binary_byte(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return i;
    if (c == 0x7f) return i;
  }
  return text.size();
}

}  // namespace

void check_json_text(std::string_view text, const std::string& source) {
  if (const std::size_t b = first_binary_byte(text); b < text.size()) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(text[b])));
    throw Error(source + ": byte " + std::to_string(b) + ": control byte " + hex +
                ": not a JSON text file (binary data?)");
  }
  Checker checker;
  const bool ok = json::sax_parse(text.begin(), text.end(), &checker, json::input_format_t::json,
                                  /*strict=*/true, /*ignore_comments=*/true);
  if (!ok) {
    if (checker.duplicate()) throw Error(source + ": " + checker.error());
    const std::string where = checker.path();
    throw Error(source + ": JSON parse error at byte " + std::to_string(checker.byte()) +
                (where.empty() ? "" : " (in " + where + ")") + ": " + checker.error());
  }
}

}  // namespace avsim

// Private to libfdm: an error-reporting reader of JSBSim-format XML files (parsed by xml/parser.cpp).
//
// Every failure throws fdm::XmlError naming the file and line. Values with a `unit=` attribute
// are converted to the unit the caller asks for (JSBSim's unit names: "FT", "FT2", "LBS", "RAD",
// "SLUG*FT2" ...). Documents are reference-counted, so an Element stays valid on its own.
//
//   auto doc = fdm::xml::load_file("aircraft/uav/uav.xml");
//   fdm::xml::Element root = doc.root();
//   double area_ft2 = root.required_child("metrics").required_child("wingarea").number("FT2");
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fdm::xml {

struct DocumentData;
struct Node;

class Element {
 public:
  Element() = default;
  Element(std::shared_ptr<const DocumentData> doc, const Node* element)
      : doc_(std::move(doc)), element_(element) {}

  explicit operator bool() const { return element_ != nullptr; }

  std::string name() const;
  const std::string& file() const;
  int line() const;

  bool has_attribute(const char* name) const;
  std::string attribute(const char* name, std::string_view fallback = {}) const;
  std::string required_attribute(const char* name) const;
  // Attribute as a number; throws if present but not a number.
  double number_attribute(const char* name, double fallback) const;

  // Text content with surrounding white space trimmed.
  std::string text() const;
  // Text as one number; throws "expected a number".
  double number() const;
  // Text as a number converted from this element's unit= attribute (if any) to `to_unit`.
  double number(std::string_view to_unit) const;
  // Text split on white space into numbers.
  std::vector<double> numbers() const;

  Element parent() const;
  Element first_child(const char* name = nullptr) const;
  Element next_sibling(const char* name = nullptr) const;
  std::vector<Element> children(const char* name = nullptr) const;
  Element child(const char* name) const { return first_child(name); }
  Element required_child(const char* name) const;

  // Value of child `name` converted to `to_unit` (empty: no conversion), or fallback if absent.
  double child_number(const char* name, std::string_view to_unit, double fallback) const;
  double required_child_number(const char* name, std::string_view to_unit) const;
  std::optional<double> optional_child_number(const char* name, std::string_view to_unit) const;

  // <x>, <y>, <z> children (or <roll>, <pitch>, <yaw>: JSBSim takes either naming in any triplet;
  // `rpy` says which is looked for first), each defaulting to 0, converted from this element's
  // unit= attribute to `to_unit`. A triplet with some but not all components warns about the
  // missing ones, and about children of other names.
  Eigen::Vector3d triplet(std::string_view to_unit, bool rpy = false) const;

  [[noreturn]] void fail(const std::string& message) const;
  void warn(const std::string& message) const;
  // Warns once per child element whose name is not in `known`.
  void warn_unknown_children(std::initializer_list<std::string_view> known) const;

  // The element's node (xml/document_impl.hpp): its child nodes of every kind (text pieces with
  // their lines, comments) for readers that need more than the accessors above.
  const Node* raw() const { return element_; }
  const std::shared_ptr<const DocumentData>& document() const { return doc_; }

 private:
  std::shared_ptr<const DocumentData> doc_;
  const Node* element_ = nullptr;
};

class Document {
 public:
  Element root() const;
  const std::string& file() const;

 private:
  friend Document load_file(const std::filesystem::path& path);
  friend Document load_string(std::string_view text, const std::string& file_name);
  std::shared_ptr<const DocumentData> data_;
};

// Loads and parses a file; expands DOCTYPE internal entities. Throws XmlError (file missing,
// malformed XML with its line).
Document load_file(const std::filesystem::path& path);
// Parses text as if it were a file named `file_name` (used by tests and inline definitions).
Document load_string(std::string_view text, const std::string& file_name);

// Converts `value` from unit `from` to unit `to` (JSBSim unit names, case-insensitive). An empty
// `from` or `to` means no conversion. Throws XmlError at `where` for an unknown unit or units of
// different kinds.
double convert(double value, std::string_view from, std::string_view to, const Element& where);

// True if `unit` is a unit name this loader knows.
bool is_known_unit(std::string_view unit);

// Parses a number the way JSBSim files write them (leading/trailing white space allowed,
// scientific notation). nullopt if the text is not exactly one finite decimal literal (as
// JSBSim's is_number: "nan", "inf" and hex literals are not numbers).
std::optional<double> parse_number(std::string_view text);

}  // namespace fdm::xml

// SPDX-License-Identifier: Apache-2.0
// Internal to the JSBSim importer: one parsed XML file, with the file and line
// of every element for messages, and the numeric and unit readers.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

namespace aerolpv::jsbsim {

class XmlFile {
 public:
  /// Parses `path`. @throws DataError naming the file and line of a syntax
  /// error, or a file that cannot be read.
  explicit XmlFile(std::filesystem::path path);
  XmlFile(const XmlFile&) = delete;
  XmlFile& operator=(const XmlFile&) = delete;

  const std::filesystem::path& path() const { return path_; }
  pugi::xml_node root() const { return doc_.document_element(); }
  /// 1-based line of `node` in the file.
  int line(const pugi::xml_node& node) const;
  /// `file:line: <element>` for messages.
  std::string where(const pugi::xml_node& node) const;

  /// The element's text as a finite number. @throws DataError.
  double number(const pugi::xml_node& node) const;
  /// The text of child `name` as a number, converted by its `unit` attribute
  /// to SI with `convert` (see the readers below). @throws DataError when the
  /// child is missing and there is no default.
  double child_number(const pugi::xml_node& parent, const char* name) const;

  /// Values with units, converted to SI; `fallback_unit` applies when the
  /// element has no `unit` attribute (JSBSim's defaults). @throws DataError
  /// for a unit outside the allowed list, naming the list.
  double length_m(const pugi::xml_node& node, std::string_view fallback_unit) const;
  double area_m2(const pugi::xml_node& node) const;
  double mass_kg(const pugi::xml_node& node) const;
  double inertia_kg_m2(const pugi::xml_node& node) const;
  double force_n(const pugi::xml_node& node) const;
  double angle_rad(const pugi::xml_node& node, std::string_view fallback_unit) const;
  /// A `<location unit=...>` with x, y, z children, in m (structural frame:
  /// x aft, y right, z up).
  struct Location {
    double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  };
  Location location(const pugi::xml_node& node) const;

  /// Every number in a whitespace-separated text (table data), with the line
  /// each starts on. @throws DataError for a token that is not a finite number.
  struct Token {
    double value;
    int line;
  };
  std::vector<std::vector<Token>> number_rows(const pugi::xml_node& node) const;

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;

 private:
  std::filesystem::path path_;
  std::string text_;
  pugi::xml_document doc_;
  std::vector<size_t> line_starts_;
};

/// An element's text with surrounding white space removed.
std::string trimmed_text(const pugi::xml_node& node);

}  // namespace aerolpv::jsbsim

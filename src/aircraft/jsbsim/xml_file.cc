// SPDX-License-Identifier: Apache-2.0
#include "xml_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/tables/table_csv.h"

namespace aerolpv::jsbsim {
namespace {

struct UnitFactor {
  std::string_view name;
  double to_si;
};

double convert(const XmlFile& f, const pugi::xml_node& node, std::string_view fallback, std::string_view what,
               std::initializer_list<UnitFactor> units) {
  const double v = f.number(node);
  const pugi::xml_attribute a = node.attribute("unit");
  const std::string unit = a ? std::string(a.value()) : std::string(fallback);
  for (const UnitFactor& u : units) {
    if (u.name == unit) return v * u.to_si;
  }
  std::string allowed;
  for (const UnitFactor& u : units) allowed += (allowed.empty() ? "" : ", ") + std::string(u.name);
  f.fail(node, fmt::format("unit '{}' is not a {} unit (allowed: {})", unit, what, allowed));
}

}  // namespace

std::string trimmed_text(const pugi::xml_node& node) {
  std::string s = node.child_value();
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

XmlFile::XmlFile(std::filesystem::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec)) {
    throw DataError(fmt::format("{}: no such file", path_.string()));
  }
  text_ = read_text_file(path_);
  line_starts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  const pugi::xml_parse_result r = doc_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_auto);
  if (!r) {
    const size_t off = static_cast<size_t>(std::max<std::ptrdiff_t>(0, r.offset));
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), off);
    throw DataError(fmt::format("{}:{}: malformed XML: {}", path_.string(), it - line_starts_.begin(), r.description()));
  }
  if (!doc_.document_element()) throw DataError(fmt::format("{}: no root element", path_.string()));
}

int XmlFile::line(const pugi::xml_node& node) const {
  const std::ptrdiff_t off = node.offset_debug();
  if (off < 0) return 0;
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<size_t>(off));
  return static_cast<int>(it - line_starts_.begin());
}

std::string XmlFile::where(const pugi::xml_node& node) const {
  return fmt::format("{}:{}: <{}>", path_.string(), line(node), node.name());
}

void XmlFile::fail(const pugi::xml_node& node, const std::string& what) const {
  throw DataError(fmt::format("{}: {}", where(node), what));
}

double XmlFile::number(const pugi::xml_node& node) const {
  const std::string s = trimmed_text(node);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    fail(node, fmt::format("'{}' is not a number", s));
  }
  if (!std::isfinite(v) || std::abs(v) > kMaxTableMagnitude) fail(node, fmt::format("'{}' is not a finite number", s));
  return v;
}

double XmlFile::child_number(const pugi::xml_node& parent, const char* name) const {
  const pugi::xml_node c = parent.child(name);
  if (!c) fail(parent, fmt::format("has no <{}>", name));
  return number(c);
}

double XmlFile::length_m(const pugi::xml_node& node, std::string_view fallback_unit) const {
  return convert(*this, node, fallback_unit, "length",
                 {{"FT", units::kFtToM}, {"IN", units::kFtToM / 12.0}, {"M", 1.0}, {"CM", 0.01}, {"MM", 0.001}});
}

double XmlFile::area_m2(const pugi::xml_node& node) const {
  return convert(*this, node, "FT2", "area",
                 {{"FT2", units::kFt2ToM2}, {"M2", 1.0}, {"IN2", units::kFt2ToM2 / 144.0}});
}

double XmlFile::mass_kg(const pugi::xml_node& node) const {
  return convert(*this, node, "LBS", "mass", {{"LBS", units::kLbToKg}, {"KG", 1.0}, {"SLUG", units::kLbfToN / units::kFtToM}});
}

double XmlFile::inertia_kg_m2(const pugi::xml_node& node) const {
  return convert(*this, node, "SLUG*FT2", "moment of inertia", {{"SLUG*FT2", units::kSlugFt2ToKgM2}, {"KG*M2", 1.0}});
}

double XmlFile::force_n(const pugi::xml_node& node) const {
  return convert(*this, node, "LBS", "force", {{"LBS", units::kLbfToN}, {"N", 1.0}});
}

double XmlFile::angle_rad(const pugi::xml_node& node, std::string_view fallback_unit) const {
  return convert(*this, node, fallback_unit, "angle", {{"DEG", units::kDegToRad}, {"RAD", 1.0}});
}

XmlFile::Location XmlFile::location(const pugi::xml_node& node) const {
  const pugi::xml_attribute a = node.attribute("unit");
  const std::string unit = a ? a.value() : "IN";
  Location out;
  double* coords[3] = {&out.x_m, &out.y_m, &out.z_m};
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const pugi::xml_node c = node.child(names[k]);
    if (!c) {
      if (k == 1) continue;  // y is optional for the longitudinal model
      fail(node, fmt::format("has no <{}>", names[k]));
    }
    // The coordinate's own unit, else the location's.
    *coords[k] = length_m(c, unit);
  }
  return out;
}

std::vector<std::vector<XmlFile::Token>> XmlFile::number_rows(const pugi::xml_node& node) const {
  const std::string s = node.child_value();
  int line_no = line(node);
  // offset_debug points at the element's '<': the text starts after the tag,
  // possibly on the same line.
  std::vector<std::vector<Token>> rows;
  std::vector<Token> row;
  size_t i = 0;
  while (i < s.size()) {
    const char ch = s[i];
    if (ch == '\n') {
      if (!row.empty()) rows.push_back(std::move(row));
      row.clear();
      ++line_no;
      ++i;
      continue;
    }
    if (ch == ' ' || ch == '\t' || ch == '\r' || ch == ',') {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r' && s[j] != '\n' && s[j] != ',') ++j;
    const std::string tok = s.substr(i, j - i);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || end != tok.data() + tok.size() || !std::isfinite(v)) {
      throw DataError(fmt::format("{}:{}: <{}>: '{}' is not a finite number", path_.string(), line_no, node.name(), tok));
    }
    row.push_back({v, line_no});
    i = j;
  }
  if (!row.empty()) rows.push_back(std::move(row));
  return rows;
}

}  // namespace aerolpv::jsbsim

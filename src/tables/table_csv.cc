// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/tables/table_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {
namespace {

std::string_view trim_cell(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(trim_cell(line.substr(start)));
      break;
    }
    cells.push_back(trim_cell(line.substr(start, comma - start)));
    start = comma + 1;
  }
  return cells;
}

struct Line {
  int number;  // 1-based line number in the file
  std::string_view text;
};

/// The non-comment, non-blank lines of `text` with their line numbers.
std::vector<Line> content_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    const std::string_view line = trim_cell(text.substr(start, end - start));
    if (!line.empty() && line.front() != '#') lines.push_back({number, line});
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

double parse_number(std::string_view cell, const std::string& source, int line) {
  double value = 0.0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  // from_chars rejects a leading '+': accept one, but not "+-1" or "++1".
  if (!cell.empty() && *first == '+') ++first;
  const bool sign_after_plus = first != cell.data() && first != last && (*first == '+' || *first == '-');
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (cell.empty() || sign_after_plus || ec != std::errc() || ptr != last) {
    throw DataError(fmt::format("{}:{}: '{}' is not a number", source, line, cell));
  }
  if (!std::isfinite(value)) {
    throw DataError(fmt::format("{}:{}: '{}' is not a finite number", source, line, cell));
  }
  // Differences of numbers near the largest double overflow (the lookup
  // computes b - a and x - x0); no aircraft datum is anywhere near this.
  if (std::abs(value) > kMaxTableMagnitude) {
    throw DataError(fmt::format("{}:{}: '{}' is outside the allowed range [-1e300, 1e300] for table data",
                                source, line, cell));
  }
  return value;
}

void require_increasing(const std::vector<double>& b, const std::vector<int>& lines,
                        const std::string& source, const std::string& what) {
  for (size_t i = 1; i < b.size(); ++i) {
    if (!(b[i] > b[i - 1])) {
      throw DataError(fmt::format("{}:{}: {} breakpoints must increase strictly, but {} follows {}",
                                  source, lines[i], what, b[i], b[i - 1]));
    }
  }
}

}  // namespace

Table1D parse_table1d_csv(std::string_view text, const std::string& source,
                          const std::string& table_name, const std::string& expected_x) {
  const std::vector<Line> lines = content_lines(text);
  if (lines.empty()) throw DataError(fmt::format("{}: no header and no data", source));
  const auto header = split_commas(lines[0].text);
  if (header.size() != 2 || header[0] != expected_x || header[1] != "value") {
    throw DataError(fmt::format("{}:{}: header '{}' should be '{},value' (variable name and unit)",
                                source, lines[0].number, lines[0].text, expected_x));
  }
  if (lines.size() < 2) throw DataError(fmt::format("{}: header but no data rows", source));
  std::vector<double> x, y;
  std::vector<int> numbers;
  for (size_t k = 1; k < lines.size(); ++k) {
    const auto cells = split_commas(lines[k].text);
    if (cells.size() != 2) {
      throw DataError(fmt::format("{}:{}: expected 2 cells, found {}", source, lines[k].number,
                                  cells.size()));
    }
    x.push_back(parse_number(cells[0], source, lines[k].number));
    y.push_back(parse_number(cells[1], source, lines[k].number));
    numbers.push_back(lines[k].number);
  }
  require_increasing(x, numbers, source, expected_x);
  return Table1D(table_name, Axis{expected_x, std::move(x)}, std::move(y));
}

Table2D parse_table2d_csv(std::string_view text, const std::string& source,
                          const std::string& table_name, const std::string& expected_row,
                          const std::string& expected_col) {
  const std::vector<Line> lines = content_lines(text);
  if (lines.empty()) throw DataError(fmt::format("{}: no header and no data", source));
  const auto header = split_commas(lines[0].text);
  const std::string expected_corner = expected_row + "\\" + expected_col;
  if (header.size() < 2 || header[0] != expected_corner) {
    throw DataError(fmt::format(
        "{}:{}: header starts '{}' but should start '{}' (row\\column variable names and units)",
        source, lines[0].number, header.empty() ? std::string_view() : header[0],
        expected_corner));
  }
  std::vector<double> cols;
  std::vector<int> col_lines;
  for (size_t j = 1; j < header.size(); ++j) {
    cols.push_back(parse_number(header[j], source, lines[0].number));
    col_lines.push_back(lines[0].number);
  }
  require_increasing(cols, col_lines, source, expected_col);
  if (lines.size() < 2) throw DataError(fmt::format("{}: header but no data rows", source));
  std::vector<double> rows, values;
  std::vector<int> row_lines;
  for (size_t k = 1; k < lines.size(); ++k) {
    const auto cells = split_commas(lines[k].text);
    if (cells.size() != header.size()) {
      throw DataError(fmt::format("{}:{}: expected {} cells like the header, found {}", source,
                                  lines[k].number, header.size(), cells.size()));
    }
    rows.push_back(parse_number(cells[0], source, lines[k].number));
    row_lines.push_back(lines[k].number);
    for (size_t j = 1; j < cells.size(); ++j) {
      values.push_back(parse_number(cells[j], source, lines[k].number));
    }
  }
  require_increasing(rows, row_lines, source, expected_row);
  return Table2D(table_name, Axis{expected_row, std::move(rows)}, Axis{expected_col, std::move(cols)},
                 std::move(values));
}

std::string read_text_file(const std::filesystem::path& path) {
  // Only regular files (after symlinks) of bounded size: a FIFO would block
  // the loader forever and /dev/zero would exhaust memory.
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    throw DataError(fmt::format("{}: cannot open file (it does not exist)", path.string()));
  }
  if (!std::filesystem::is_regular_file(st)) {
    throw DataError(fmt::format("{}: not a regular file (a {}); data files must be regular files",
                                path.string(),
                                std::filesystem::is_directory(st) ? "directory"
                                : std::filesystem::is_fifo(st)    ? "FIFO"
                                : std::filesystem::is_character_file(st) || std::filesystem::is_block_file(st)
                                    ? "device"
                                    : "special file"));
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxTextFileBytes) {
    throw DataError(fmt::format("{}: {} bytes is larger than the allowed {} bytes for a data file",
                                path.string(), size, kMaxTextFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(fmt::format("{}: cannot open file", path.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw DataError(fmt::format("{}: read error", path.string()));
  return ss.str();
}

Table1D read_table1d_csv(const std::filesystem::path& path, const std::string& table_name,
                         const std::string& expected_x) {
  return parse_table1d_csv(read_text_file(path), path.string(), table_name, expected_x);
}

Table2D read_table2d_csv(const std::filesystem::path& path, const std::string& table_name,
                         const std::string& expected_row, const std::string& expected_col) {
  return parse_table2d_csv(read_text_file(path), path.string(), table_name, expected_row,
                           expected_col);
}

}  // namespace aerolpv

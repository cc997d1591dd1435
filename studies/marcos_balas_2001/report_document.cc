// SPDX-License-Identifier: Apache-2.0
/// @file
/// Markdown and HTML rendering of the report's document model
/// (marcos_balas_2001/report_document.h).

#include "marcos_balas_2001/report_document.h"

#include <cctype>
#include <sstream>

#include "aerolpv/io/html_text.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

}  // namespace

std::string to_markdown(const Document& d) {
  std::ostringstream os;
  os << "# " << d.title << "\n\n";
  for (const Block& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::kHeading: os << std::string(static_cast<size_t>(b.level), '#') << ' ' << b.text << "\n\n"; break;
      case Block::Kind::kParagraph: os << b.text << "\n\n"; break;
      case Block::Kind::kBullets:
        for (const std::string& i : b.items) os << "- " << i << "\n";
        os << "\n";
        break;
      case Block::Kind::kTable: {
        os << "|";
        for (const std::string& c : b.table.header) os << ' ' << md_cell(c) << " |";
        os << "\n|";
        for (size_t i = 0; i < b.table.header.size(); ++i) os << "---|";
        os << "\n";
        for (const auto& r : b.table.rows) {
          os << "|";
          for (const std::string& c : r) os << ' ' << md_cell(c) << " |";
          os << "\n";
        }
        os << "\n";
        break;
      }
      case Block::Kind::kImage: os << "![" << b.text << "](" << b.src << ")\n\n*" << b.text << "*\n\n"; break;
      case Block::Kind::kPre: os << "```\n" << b.text << (b.text.empty() || b.text.back() != '\n' ? "\n" : "") << "```\n\n"; break;
    }
  }
  return os.str();
}

namespace {

constexpr const char* kHtmlStyle = R"(body{font-family:-apple-system,"Segoe UI",Helvetica,Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.45;color:#222}
table{border-collapse:collapse;margin:0.8em 0;font-size:0.86em}th,td{border:1px solid #bbb;padding:3px 7px;vertical-align:top}
th{background:#f0f0f0;text-align:left}td{text-align:left}td.num{text-align:right;white-space:nowrap}tr.paper td{color:#555;background:#fafafa}
code{background:#f4f4f4;padding:0 3px;border-radius:3px}pre{background:#f6f6f6;padding:0.8em;overflow-x:auto;font-size:0.85em}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-style:italic;color:#444;font-size:0.9em}
#image-check{color:#666;font-size:0.85em})";

constexpr const char* kHtmlScript = R"(<script>
// Counts the images that loaded (naturalWidth > 0) and writes the counts into
// the DOM, for scripts/check_report_html.py (headless Chromium --dump-dom).
window.addEventListener('load', function () {
  var images = document.images, loaded = 0;
  for (var i = 0; i < images.length; i++) {
    if (images[i].complete && images[i].naturalWidth > 0) loaded++;
  }
  var d = document.getElementById('image-check');
  d.setAttribute('data-loaded', String(loaded));
  d.setAttribute('data-total', String(images.length));
  d.setAttribute('data-state', 'done');
  d.textContent = loaded + ' of ' + images.length + ' figures loaded.';
});
</script>)";

/// A cell that is a number (possibly bold, with a note in parentheses) is right-aligned.
bool is_numeric(const std::string& c) {
  size_t i = 0;
  while (i < c.size() && (c[i] == '*' || c[i] == ' ')) ++i;
  if (i < c.size() && (c[i] == '-' || c[i] == '+')) ++i;
  return i < c.size() && std::isdigit(static_cast<unsigned char>(c[i])) && c.find(' ', i) == std::string::npos
             ? true
             : (i < c.size() && std::isdigit(static_cast<unsigned char>(c[i])) && c.find("(coverage") != std::string::npos);
}

/// GitHub-style anchor of a heading: lower case, spaces to '-', other punctuation dropped.
std::string slug(const std::string& text) {
  std::string out;
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) out += static_cast<char>(std::tolower(c));
    else if (ch == ' ' || ch == '-') out += '-';
  }
  return out;
}

}  // namespace

std::string to_html(const Document& d) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(d.title)
     << "</title>\n<style>" << kHtmlStyle << "</style>\n</head>\n<body>\n<h1>" << inline_html(d.title) << "</h1>\n";
  for (const Block& b : d.blocks) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        os << "<h" << b.level << " id=\"" << slug(b.text) << "\">" << inline_html(b.text) << "</h" << b.level << ">\n";
        break;
      case Block::Kind::kParagraph: os << "<p>" << inline_html(b.text) << "</p>\n"; break;
      case Block::Kind::kBullets:
        os << "<ul>\n";
        for (const std::string& i : b.items) os << "<li>" << inline_html(i) << "</li>\n";
        os << "</ul>\n";
        break;
      case Block::Kind::kTable: {
        os << "<table>\n<thead><tr>";
        for (const std::string& c : b.table.header) os << "<th>" << inline_html(c) << "</th>";
        os << "</tr></thead>\n<tbody>\n";
        for (const auto& r : b.table.rows) {
          const bool paper_row = r.size() > 2 && r[2] == "paper";
          os << (paper_row ? "<tr class=\"paper\">" : "<tr>");
          for (const std::string& c : r) os << (is_numeric(c) ? "<td class=\"num\">" : "<td>") << inline_html(c) << "</td>";
          os << "</tr>\n";
        }
        os << "</tbody>\n</table>\n";
        break;
      }
      case Block::Kind::kImage:
        os << "<figure><img src=\"" << html_escape(b.src) << "\" alt=\"" << html_escape(b.text)
           << "\"><figcaption>" << inline_html(b.text) << "</figcaption></figure>\n";
        break;
      case Block::Kind::kPre: os << "<pre>" << html_escape(b.text) << "</pre>\n"; break;
    }
  }
  os << "<p id=\"image-check\" data-state=\"pending\" data-loaded=\"0\" data-total=\"0\">Figure check pending "
        "(needs JavaScript).</p>\n"
     << kHtmlScript << "\n</body>\n</html>\n";
  return os.str();
}
}  // namespace aerolpv::marcos_balas_2001

// SPDX-License-Identifier: Apache-2.0
// Markdown-to-HTML text of the generated reports (io/html_text.h).

#include "aerolpv/io/html_text.h"

namespace aerolpv {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string inline_html(const std::string& s) {
  std::string out;
  size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '`') {
      const size_t e = s.find('`', i + 1);
      if (e != std::string::npos) {
        out += "<code>" + html_escape(s.substr(i + 1, e - i - 1)) + "</code>";
        i = e + 1;
        continue;
      }
    }
    if (s.compare(i, 2, "**") == 0) {
      const size_t e = s.find("**", i + 2);
      if (e != std::string::npos) {
        out += "<strong>" + inline_html(s.substr(i + 2, e - i - 2)) + "</strong>";
        i = e + 2;
        continue;
      }
    }
    if (s[i] == '[') {
      const size_t m = s.find("](", i);
      const size_t e = m == std::string::npos ? m : s.find(')', m);
      if (m != std::string::npos && e != std::string::npos && s.find('\n', i) > e) {
        out += "<a href=\"" + html_escape(s.substr(m + 2, e - m - 2)) + "\">" + inline_html(s.substr(i + 1, m - i - 1)) +
               "</a>";
        i = e + 1;
        continue;
      }
    }
    if (s[i] == '*' && i + 1 < s.size() && s[i + 1] != ' ') {
      const size_t e = s.find('*', i + 1);
      if (e != std::string::npos && e > i + 1) {
        out += "<em>" + inline_html(s.substr(i + 1, e - i - 1)) + "</em>";
        i = e + 1;
        continue;
      }
    }
    out += html_escape(std::string(1, s[i]));
    ++i;
  }
  return out;
}

}  // namespace aerolpv

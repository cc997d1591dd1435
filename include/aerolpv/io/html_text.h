// SPDX-License-Identifier: Apache-2.0
/// @file
/// The small Markdown-to-HTML text conversion of the generated reports
/// (`reproduce`, `control-study`): HTML escaping and the inline subset
/// `code`, **bold**, *italic* and [text](url).
#pragma once

#include <string>

namespace aerolpv {

/// `&`, `<`, `>` and `"` as entities.
std::string html_escape(const std::string& s);

/// Inline Markdown subset -> HTML: `code`, **bold**, *italic*, [text](url);
/// everything else escaped.
std::string inline_html(const std::string& s);

}  // namespace aerolpv

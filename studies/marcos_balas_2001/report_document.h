// SPDX-License-Identifier: Apache-2.0
/// @file
/// A small document model for the reproduction's report: headings,
/// paragraphs, bullet lists, tables, images and preformatted text, rendered
/// as Markdown and as HTML from the same blocks, so both formats carry the
/// same content (marcos_balas_2001/report.h). The HTML counts its loaded
/// images on load (for scripts/check_report_html.py).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace aerolpv::marcos_balas_2001 {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct Block {
  enum class Kind { kHeading, kParagraph, kBullets, kTable, kImage, kPre };
  Kind kind = Kind::kParagraph;
  int level = 2;
  std::string text;  // heading, paragraph, image caption, pre text
  std::vector<std::string> items;
  Table table;
  std::string src;  // image
};

struct Document {
  std::string title;
  std::vector<Block> blocks;
  void h(int level, std::string text) { blocks.push_back({Block::Kind::kHeading, level, std::move(text), {}, {}, {}}); }
  void p(std::string text) { blocks.push_back({Block::Kind::kParagraph, 0, std::move(text), {}, {}, {}}); }
  void list(std::vector<std::string> items) { blocks.push_back({Block::Kind::kBullets, 0, {}, std::move(items), {}, {}}); }
  void table(Table t) { blocks.push_back({Block::Kind::kTable, 0, {}, {}, std::move(t), {}}); }
  void image(std::string src, std::string caption) {
    blocks.push_back({Block::Kind::kImage, 0, std::move(caption), {}, {}, std::move(src)});
  }
  void pre(std::string text) { blocks.push_back({Block::Kind::kPre, 0, std::move(text), {}, {}, {}}); }
};

/// The document as Markdown (`# title`, GitHub tables).
std::string to_markdown(const Document& d);
/// The document as a standalone HTML page.
std::string to_html(const Document& d);

}  // namespace aerolpv::marcos_balas_2001

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Small helpers the steps of the reproduction share (plan, analyse,
/// claims): names of deflections and trim points, number formats, row and
/// figure lookup.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "aerolpv/analysis/model_comparison.h"
#include "marcos_balas_2001/paper_data.h"
#include "marcos_balas_2001/result.h"

namespace aerolpv::marcos_balas_2001 {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The deflections of Table 3 (and of Table 4).
inline constexpr std::array<const char*, 3> kTableDeflections = {"1", "2", "3"};

/// File-name part of a deflection: `defl1`, `strong`, `figure1`.
inline std::string deflection_tag(const std::string& defl) {
  if (defl == "strong" || defl == "figure1") return defl;
  return "defl" + defl;
}

/// Human name of a deflection: "deflection 1", "the strong doublet".
inline std::string deflection_name(const std::string& defl) {
  if (defl == "strong") return "the strong doublet";
  if (defl == "figure1") return "Fig. 1's step";
  return "deflection " + defl;
}

inline std::string point_text(const PaperTrimPoint& p) {
  return fmt::format("{:g} deg, {:g} m/s, {:g} m", p.alpha_deg, p.speed_m_s, p.altitude_m);
}

/// The error index sum of a comparison that covered the whole run.
inline std::optional<double> complete_sum(const RunComparison& c) {
  if (!c.index || c.index->coverage < 1.0 - 1e-12 || !std::isfinite(c.index->sum)) return std::nullopt;
  return c.index->sum;
}

inline std::string sci(double v) { return format_or_na(v, "{:.2e}"); }

inline double decades(double a, double b) { return std::log10(a / b); }

inline std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

inline const ErrorTableRow* find_row(const std::vector<ErrorTableRow>& rows, const std::string& label,
                                     const std::string& defl) {
  for (const ErrorTableRow& r : rows) {
    if (r.model_label == label && r.deflection == defl) return &r;
  }
  return nullptr;
}

inline const FigureRecord* find_figure(const std::vector<FigureRecord>& figs, const std::string& id) {
  for (const FigureRecord& f : figs) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

/// `fig3` ... `fig8` of a slot: deflection 1 or the strong doublet.
inline int slot_figure_number(ModelSlot slot, bool strong) { return slot_info(slot).deflection1_figure + (strong ? 1 : 0); }

}  // namespace aerolpv::marcos_balas_2001

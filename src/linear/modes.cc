// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/linear/modes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/json_number.h"

namespace aerolpv {
namespace {


using Complex = std::complex<double>;
constexpr double kLn2 = 0.69314718055994530942;

/// Relative tolerance below which an imaginary part counts as zero.
bool is_real(const Complex& l) { return std::abs(l.imag()) <= 1e-12 * std::max(1.0, std::abs(l)); }

double short_period_score(const StateVectord& p) { return p(StateIndex::kAlpha) + p(StateIndex::kPitchRate); }
double phugoid_score(const StateVectord& p) { return p(StateIndex::kSpeed) + p(StateIndex::kPitch); }

std::string format_eigenvalue(const Complex& l);

}  // namespace

void characterise_mode(ModeInfo& mode) {
  mode.found = true;
  if (mode.eigenvalues.size() == 1) {
    const double l = mode.eigenvalues[0].real();
    mode.oscillatory = false;
    if (l != 0.0) mode.time_constant_s = 1.0 / std::abs(l);
    if (l < 0.0) mode.time_to_half_s = kLn2 / -l;
    if (l > 0.0) mode.time_to_double_s = kLn2 / l;
    return;
  }
  const Complex l1 = mode.eigenvalues[0], l2 = mode.eigenvalues[1];
  if (!is_real(l1)) {
    mode.oscillatory = true;
    const double sigma = l1.real(), omega = std::abs(l1.imag());
    mode.natural_frequency_rad_s = std::abs(l1);
    mode.damping_ratio = -sigma / mode.natural_frequency_rad_s;
    mode.period_s = 2.0 * units::kPi / omega;
    if (sigma < 0.0) mode.time_to_half_s = kLn2 / -sigma;
    if (sigma > 0.0) mode.time_to_double_s = kLn2 / sigma;
    return;
  }
  mode.oscillatory = false;
  const double a = l1.real(), b = l2.real();
  if (a * b > 0.0) {
    mode.natural_frequency_rad_s = std::sqrt(a * b);
    mode.damping_ratio = -(a + b) / (2.0 * mode.natural_frequency_rad_s);
  } else if (a * b < 0.0) {
    // roots of opposite sign (a saddle: negative stiffness, s^2 - (l1 + l2) s - |l1 l2|):
    // omega_n = sqrt(|l1 l2|) and zeta = -(l1 + l2) / (2 omega_n), so that the
    // published sqrt(l1 l2) convention extends with the sign shown by `note`
    mode.natural_frequency_rad_s = std::sqrt(-a * b);
    mode.damping_ratio = -(a + b) / (2.0 * mode.natural_frequency_rad_s);
  }
  // Amplitude halves at the rate of the slowest root when both decay.
  if (a < 0.0 && b < 0.0) mode.time_to_half_s = kLn2 / -std::max(a, b);
  const double fastest_growth = std::max(a, b);
  if (fastest_growth > 0.0) mode.time_to_double_s = kLn2 / fastest_growth;
}

namespace {

std::string format_eigenvalue(const Complex& l) {
  if (is_real(l)) return fmt::format("{:.6g}", l.real());
  return fmt::format("{:.6g} {} {:.6g}j", l.real(), l.imag() < 0 ? '-' : '+', std::abs(l.imag()));
}

}  // namespace

std::string_view to_string(ModeKind kind) { return enum_name(kind); }

std::string ModeInfo::describe() const {
  if (!found) return fmt::format("{}: not identified", to_string(kind));
  std::string ev;
  for (size_t i = 0; i < eigenvalues.size(); ++i) {
    if (i > 0) ev += ", ";
    ev += format_eigenvalue(eigenvalues[i]);
  }
  auto opt = [](const char* label, double v, const char* unit) {
    return std::isfinite(v) ? fmt::format(", {} {:.4g}{}", label, v, unit) : std::string();
  };
  std::string out = fmt::format("{}: {} 1/s{}{}{}{}{}{}", to_string(kind), ev,
                                opt("omega_n", natural_frequency_rad_s, " rad/s"),
                                opt("zeta", damping_ratio, ""), opt("period", period_s, " s"),
                                opt("time constant", time_constant_s, " s"),
                                opt("t_half", time_to_half_s, " s"),
                                opt("t_double", time_to_double_s, " s"));
  if (!note.empty()) out += " (" + note + ")";
  return out;
}

nlohmann::json ModeInfo::to_json() const {
  nlohmann::json j;
  j["kind"] = std::string(to_string(kind));
  j["found"] = found;
  j["oscillatory"] = oscillatory;
  nlohmann::json ev = nlohmann::json::array();
  for (const Complex& l : eigenvalues) ev.push_back({{"re", json_number(l.real())}, {"im", json_number(l.imag())}});
  j["eigenvalues"] = ev;
  j["natural_frequency_rad_s"] = json_number(natural_frequency_rad_s);
  j["damping_ratio"] = json_number(damping_ratio);
  j["period_s"] = json_number(period_s);
  j["time_constant_s"] = json_number(time_constant_s);
  j["time_to_half_s"] = json_number(time_to_half_s);
  j["time_to_double_s"] = json_number(time_to_double_s);
  nlohmann::json p = nlohmann::json::object();
  for (int i = 0; i < kNumStates; ++i) p[std::string(kStateNames[static_cast<size_t>(i)])] = json_number(participation(i));
  j["participation"] = p;
  j["note"] = note;
  return j;
}

ModalAnalysis analyze_modes(const StateMatrix& a) {
  if (!a.allFinite()) throw InputError("analyze_modes: the state matrix A has a non-finite entry");
  ModalAnalysis out;
  out.short_period.kind = ModeKind::kShortPeriod;
  out.phugoid.kind = ModeKind::kPhugoid;
  out.height.kind = ModeKind::kHeight;

  Eigen::EigenSolver<StateMatrix> es(a, /*computeEigenvectors=*/true);
  if (es.info() != Eigen::Success) {
    out.message = "eigen-decomposition of A failed to converge";
    return out;
  }
  // Sort by decreasing modulus (fast modes first), a pair's positive imaginary part first.
  std::array<int, kNumStates> order;
  std::iota(order.begin(), order.end(), 0);
  const auto& ev = es.eigenvalues();
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    const double mi = std::abs(ev(i)), mj = std::abs(ev(j));
    if (std::abs(mi - mj) > 1e-12 * std::max(mi, mj)) return mi > mj;
    return ev(i).imag() > ev(j).imag();
  });
  for (int k = 0; k < kNumStates; ++k) {
    out.eigenvalues(k) = ev(order[static_cast<size_t>(k)]);
    out.eigenvectors.col(k) = es.eigenvectors().col(order[static_cast<size_t>(k)]).normalized();
  }

  // Participation factors.
  const Eigen::FullPivLU<ModalAnalysis::ComplexMatrix> lu(out.eigenvectors);
  const double rcond = lu.rcond();
  if (lu.isInvertible() && rcond > 1e-12) {
    const ModalAnalysis::ComplexMatrix left = lu.inverse();
    for (int k = 0; k < kNumStates; ++k) {
      for (int i = 0; i < kNumStates; ++i) out.participation(i, k) = std::abs(out.eigenvectors(i, k) * left(k, i));
    }
  } else {
    out.participation_from_left_eigenvectors = false;
    const double deg = units::kDegToRad;
    const StateVectord scale = (StateVectord() << deg, deg, 1.0, deg, 10.0).finished();
    for (int k = 0; k < kNumStates; ++k) {
      for (int i = 0; i < kNumStates; ++i) out.participation(i, k) = std::abs(out.eigenvectors(i, k)) / scale(i);
    }
  }
  for (int k = 0; k < kNumStates; ++k) {
    const double s = out.participation.col(k).sum();
    if (s > 0.0) out.participation.col(k) /= s;
  }

  // 1. Height mode: the real eigenvalue with the largest altitude participation.
  int height = -1;
  for (int k = 0; k < kNumStates; ++k) {
    if (!is_real(out.eigenvalues(k))) continue;
    if (height < 0 || out.participation(StateIndex::kAltitude, k) > out.participation(StateIndex::kAltitude, height)) height = k;
  }
  std::vector<int> rest;
  for (int k = 0; k < kNumStates; ++k) {
    if (k != height) rest.push_back(k);
  }
  // Conjugate partner of each remaining eigenvalue (-1 for real ones).
  auto partner = [&](int k) {
    if (is_real(out.eigenvalues(k))) return -1;
    int best = -1;
    double dist = std::numeric_limits<double>::infinity();
    for (int j : rest) {
      if (j == k) continue;
      const double d = std::abs(out.eigenvalues(j) - std::conj(out.eigenvalues(k)));
      if (d < dist) {
        dist = d;
        best = j;
      }
    }
    return best;
  };

  // 2. Split the other four into a short-period set and a phugoid set.
  double best_score = -1.0;
  std::array<int, 2> best_sp{-1, -1}, best_ph{-1, -1};
  if (height >= 0 && rest.size() == 4) {
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        const int a0 = rest[static_cast<size_t>(i)], a1 = rest[static_cast<size_t>(j)];
        std::array<int, 2> ph{-1, -1};
        int n = 0;
        for (int k : rest) {
          if (k != a0 && k != a1) ph[static_cast<size_t>(n++)] = k;
        }
        // Conjugate pairs must stay together.
        const auto valid = [&](int x, int y) {
          const int px = partner(x);
          return px < 0 ? partner(y) < 0 : px == y;
        };
        if (!valid(a0, a1) || !valid(ph[0], ph[1])) continue;
        const StateVectord psp = out.participation.col(a0) + out.participation.col(a1);
        const StateVectord pph = out.participation.col(ph[0]) + out.participation.col(ph[1]);
        const double score = short_period_score(psp) + phugoid_score(pph);
        if (score > best_score) {
          best_score = score;
          best_sp = {a0, a1};
          best_ph = ph;
        }
      }
    }
  }
  if (height < 0 || best_sp[0] < 0) {
    out.message = "modes not identified: no admissible split of the eigenvalues";
    return out;
  }

  auto fill = [&](ModeInfo& mode, std::vector<int> idx) {
    // Pair: positive imaginary part first; real roots: larger (slower) first.
    std::sort(idx.begin(), idx.end(), [&](int x, int y) {
      const Complex lx = out.eigenvalues(x), ly = out.eigenvalues(y);
      return lx.imag() != ly.imag() ? lx.imag() > ly.imag() : lx.real() > ly.real();
    });
    mode.indices = idx;
    mode.participation.setZero();
    for (int k : idx) {
      mode.eigenvalues.push_back(out.eigenvalues(k));
      mode.participation += out.participation.col(k);
    }
    mode.participation /= static_cast<double>(idx.size());
    characterise_mode(mode);
  };
  fill(out.height, {height});
  fill(out.short_period, {best_sp[0], best_sp[1]});
  fill(out.phugoid, {best_ph[0], best_ph[1]});

  if (!out.phugoid.oscillatory) {
    const bool saddle = out.phugoid.eigenvalues[0].real() * out.phugoid.eigenvalues[1].real() < 0.0;
    out.phugoid.note = fmt::format("phugoid split into two real roots {} and {} 1/s{}",
                                   format_eigenvalue(out.phugoid.eigenvalues[0]),
                                   format_eigenvalue(out.phugoid.eigenvalues[1]),
                                   saddle ? " of opposite sign (divergent; omega_n = sqrt(-l1 l2))" : "");
  }
  if (!out.short_period.oscillatory) {
    out.short_period.note = fmt::format("short period overdamped: two real roots {} and {} 1/s",
                                        format_eigenvalue(out.short_period.eigenvalues[0]),
                                        format_eigenvalue(out.short_period.eigenvalues[1]));
  }
  const double lh = out.height.eigenvalues[0].real();
  out.height.note = lh > 0.0 ? "slightly unstable (density gradient)"
                             : (lh < 0.0 ? "slightly stable (density gradient)" : "neutral");
  if (out.short_period.oscillatory && out.phugoid.oscillatory &&
      out.short_period.natural_frequency_rad_s < out.phugoid.natural_frequency_rad_s) {
    out.short_period.note = "identified by participation, slower than the phugoid";
  }
  if (!out.participation_from_left_eigenvectors) {
    out.message = "A is (nearly) defective: participation from scaled right eigenvectors; ";
  }
  out.message += fmt::format("short period {}, phugoid {}, height mode {}",
                             out.short_period.oscillatory ? "oscillatory" : "real roots",
                             out.phugoid.oscillatory ? "oscillatory" : "real roots",
                             lh > 0.0 ? "unstable" : "stable");
  return out;
}

std::string ModalAnalysis::BriefReport() const {
  return short_period.describe() + "\n" + phugoid.describe() + "\n" + height.describe();
}

std::string ModalAnalysis::FullReport() const {
  std::ostringstream os;
  os << "Modal analysis: " << message << "\n";
  os << "  eigenvalue                          ";
  for (int i = 0; i < kNumStates; ++i) os << fmt::format("{:>10}", kStateNames[static_cast<size_t>(i)]);
  os << "   (participation)\n";
  for (int k = 0; k < kNumStates; ++k) {
    os << fmt::format("  {:<36}", format_eigenvalue(eigenvalues(k)));
    for (int i = 0; i < kNumStates; ++i) os << fmt::format("{:10.4f}", participation(i, k));
    os << "\n";
  }
  os << "  " << short_period.describe() << "\n";
  os << "  " << phugoid.describe() << "\n";
  os << "  " << height.describe() << "\n";
  return os.str();
}

nlohmann::json ModalAnalysis::to_json() const {
  nlohmann::json j;
  nlohmann::json ev = nlohmann::json::array();
  for (int k = 0; k < kNumStates; ++k) ev.push_back({{"re", json_number(eigenvalues(k).real())}, {"im", json_number(eigenvalues(k).imag())}});
  j["eigenvalues"] = ev;
  nlohmann::json p = nlohmann::json::array();
  for (int i = 0; i < kNumStates; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < kNumStates; ++k) row.push_back(json_number(participation(i, k)));
    p.push_back(row);
  }
  j["participation"] = p;
  j["participation_from_left_eigenvectors"] = participation_from_left_eigenvectors;
  j["short_period"] = short_period.to_json();
  j["phugoid"] = phugoid.to_json();
  j["height"] = height.to_json();
  j["message"] = message;
  return j;
}

}  // namespace aerolpv

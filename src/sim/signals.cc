// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/signals.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/tables/table_csv.h"

namespace aerolpv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require_finite_signal(std::string_view what, double v) {
  if (!std::isfinite(v)) throw InputError(fmt::format("{} = {} is not a finite number", what, v));
}

std::string_view trim_spec(std::string_view s) {
  const auto not_space = [](char c) { return c != ' ' && c != '\t' && c != '\r' && c != '\n'; };
  while (!s.empty() && !not_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && !not_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t pos = s.find(sep, start);
    if (pos == std::string_view::npos) {
      out.push_back(s.substr(start));
      return out;
    }
    out.push_back(s.substr(start, pos - start));
    start = pos + 1;
  }
}

// Parses the whole token as a finite double. On failure returns false and
// sets `why` to a description quoting the token.
bool parse_number(std::string_view token, double& out, std::string& why) {
  const std::string_view t = trim_spec(token);
  if (t.empty()) {
    why = "empty number";
    return false;
  }
  std::string_view digits = t;
  const bool plus = digits.front() == '+';
  if (plus) digits.remove_prefix(1);  // from_chars accepts '-' but not '+'
  if (digits.empty() || digits.front() == '+' || (plus && digits.front() == '-')) {
    why = fmt::format("malformed number '{}'", t);
    return false;
  }
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range) {
    why = fmt::format("number '{}' is out of the range of a double", t);
    return false;
  }
  if (ec != std::errc() || ptr != digits.data() + digits.size()) {
    why = fmt::format("malformed number '{}'", t);
    return false;
  }
  if (!std::isfinite(v)) {
    why = fmt::format("'{}' is not a finite number", t);
    return false;
  }
  out = v;
  return true;
}

// ---------------------------------------------------------------- grammar

struct ChannelInfo {
  std::vector<Signal>* list;
  double scale;          // grammar unit -> SI
  std::string_view unit;  // grammar unit
};

class SpecParser {
 public:
  SpecParser(std::string_view spec, const std::filesystem::path& base_dir)
      : spec_(spec), base_dir_(base_dir) {}

  void ParseInto(InputSignals& signals) {
    const std::size_t eq = spec_.find('=');
    if (eq == std::string_view::npos) {
      Fail("expected CHANNEL=KIND:ARGUMENTS with CHANNEL one of elevator, stabilizer, thrust");
    }
    const std::string_view channel = trim_spec(spec_.substr(0, eq));
    ChannelInfo info{nullptr, 1.0, ""};
    if (channel == "elevator") {
      info = {&signals.elevator, units::kDegToRad, "deg"};
    } else if (channel == "stabilizer") {
      info = {&signals.stabilizer, units::kDegToRad, "deg"};
    } else if (channel == "thrust") {
      info = {&signals.thrust, 1.0, "N"};
    } else {
      Fail(fmt::format("unknown channel '{}' (allowed: elevator, stabilizer, thrust)", channel));
    }
    channel_ = channel;
    unit_ = info.unit;
    const std::string_view body = spec_.substr(eq + 1);
    const std::size_t colon = body.find(':');
    const std::string_view kind = trim_spec(body.substr(0, colon));
    const std::string_view args =
        colon == std::string_view::npos ? std::string_view{} : body.substr(colon + 1);
    kind_ = kind;

    Signal signal = [&]() {
      if (kind == "step") return ParseStep(args, info.scale);
      if (kind == "pulses") return ParsePulses(args, info.scale);
      if (kind == "doublet") return ParseDoublet(args, info.scale);
      if (kind == "csv") return ParseCsv(args, info.scale);
      Fail(fmt::format("unknown signal kind '{}' (allowed: step, pulses, doublet, csv)", kind));
    }();
    signal.set_description(std::string(trim_spec(spec_)));
    info.list->push_back(std::move(signal));
  }

 private:
  [[noreturn]] void Fail(std::string_view detail) const {
    throw InputError(fmt::format("input spec '{}': {}", spec_, detail));
  }

  std::string Usage() const {
    if (kind_ == "step") return fmt::format("{}=step:TIME_S:AMPLITUDE_{}", channel_, unit_);
    if (kind_ == "pulses") {
      return fmt::format("{}=pulses:T0_S-T1_S:AMPLITUDE_{},T0_S-T1_S:AMPLITUDE_{},...", channel_,
                         unit_, unit_);
    }
    if (kind_ == "doublet") {
      return fmt::format("{}=doublet:START_S:HALF_WIDTH_S:AMPLITUDE_{}", channel_, unit_);
    }
    return fmt::format("{}=csv:FILE", channel_);
  }

  double Number(std::string_view token, std::string_view field) const {
    double v = 0.0;
    std::string why;
    if (!parse_number(token, v, why)) {
      Fail(fmt::format("{} for {}; expected {}", why, field, Usage()));
    }
    return v;
  }

  std::vector<std::string_view> Fields(std::string_view args, std::size_t count) const {
    std::vector<std::string_view> fields = split(args, ':');
    if (args.empty() || fields.size() != count) {
      Fail(fmt::format("'{}' has {} argument(s), expected {}: {}", trim_spec(args),
                       args.empty() ? 0 : fields.size(), count, Usage()));
    }
    return fields;
  }

  Signal ParseStep(std::string_view args, double scale) const {
    const auto f = Fields(args, 2);
    const double t = Number(f[0], "TIME_S");
    const double a = Number(f[1], "AMPLITUDE");
    return Signal::Step(t, a * scale);
  }

  Signal ParseDoublet(std::string_view args, double scale) const {
    const auto f = Fields(args, 3);
    const double t0 = Number(f[0], "START_S");
    const double w = Number(f[1], "HALF_WIDTH_S");
    const double a = Number(f[2], "AMPLITUDE");
    if (!(w > 0.0)) Fail(fmt::format("doublet half-width '{}' s must be > 0", trim_spec(f[1])));
    return Signal::Doublet(t0, w, a * scale);
  }

  Signal ParsePulses(std::string_view args, double scale) const {
    if (trim_spec(args).empty()) Fail(fmt::format("no pulses given; expected {}", Usage()));
    std::vector<Signal::Pulse> pulses;
    for (const std::string_view item_raw : split(args, ',')) {
      const std::string_view item = trim_spec(item_raw);
      const std::vector<std::string_view> parts = split(item, ':');
      if (parts.size() != 2) {
        Fail(fmt::format("pulse '{}' must be T0_S-T1_S:AMPLITUDE; expected {}", item, Usage()));
      }
      const std::string_view range = trim_spec(parts[0]);
      // The separator is a '-' that is neither a leading sign nor an exponent sign.
      std::size_t sep = std::string_view::npos;
      for (std::size_t i = 1; i < range.size(); ++i) {
        if (range[i] == '-' && range[i - 1] != 'e' && range[i - 1] != 'E') {
          sep = i;
          break;
        }
      }
      if (sep == std::string_view::npos) {
        Fail(fmt::format("pulse time range '{}' must be T0_S-T1_S; expected {}", range, Usage()));
      }
      const double t0 = Number(range.substr(0, sep), "T0_S");
      const double t1 = Number(range.substr(sep + 1), "T1_S");
      const double a = Number(parts[1], "AMPLITUDE");
      if (!(t1 > t0)) {
        Fail(fmt::format("pulse '{}' ends at {} s, not after its start {} s (need T1 > T0)", item,
                         t1, t0));
      }
      pulses.push_back({t0, t1, a * scale});
    }
    return Signal::Pulses(std::move(pulses));
  }

  Signal ParseCsv(std::string_view args, double scale) const {
    const std::string_view name = trim_spec(args);
    if (name.empty()) Fail(fmt::format("no file given; expected {}", Usage()));
    std::filesystem::path file(name);
    if (file.is_relative()) file = base_dir_ / file;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) {
      throw DataError(fmt::format("input spec '{}': input series file '{}' does not exist", spec_,
                                  file.string()));
    }
    try {
      return read_signal_csv(file, scale);  // refuses FIFOs, devices, directories
    } catch (const DataError& e) {
      throw DataError(fmt::format("input spec '{}': {}", spec_, e.what()));
    }
  }

  std::string_view spec_;
  const std::filesystem::path& base_dir_;
  std::string_view channel_, kind_, unit_;
};

}  // namespace

// ---------------------------------------------------------------- Signal

Signal Signal::Step(double time_s, double amplitude) {
  require_finite_signal("step time_s", time_s);
  require_finite_signal("step amplitude", amplitude);
  Signal s;
  s.kind_ = Kind::kStep;
  s.pulses_.push_back({time_s, kInf, amplitude});
  s.description_ = fmt::format("step at {} s, amplitude {}", time_s, amplitude);
  return s;
}

Signal Signal::Pulses(std::vector<Pulse> pulses) {
  if (pulses.empty()) throw InputError("pulse list is empty; give at least one pulse");
  for (std::size_t i = 0; i < pulses.size(); ++i) {
    const Pulse& p = pulses[i];
    require_finite_signal(fmt::format("pulse {} start_s", i), p.start_s);
    require_finite_signal(fmt::format("pulse {} end_s", i), p.end_s);
    require_finite_signal(fmt::format("pulse {} amplitude", i), p.amplitude);
    if (!(p.end_s > p.start_s)) {
      throw InputError(fmt::format("pulse {}: end_s = {} s must be greater than start_s = {} s", i,
                                   p.end_s, p.start_s));
    }
  }
  Signal s;
  s.kind_ = Kind::kPulses;
  s.description_ = fmt::format("{} pulse(s)", pulses.size());
  s.pulses_ = std::move(pulses);
  return s;
}

Signal Signal::Doublet(double start_s, double half_width_s, double amplitude) {
  require_finite_signal("doublet start_s", start_s);
  require_finite_signal("doublet half_width_s", half_width_s);
  require_finite_signal("doublet amplitude", amplitude);
  if (!(half_width_s > 0.0)) {
    throw InputError(fmt::format("doublet half_width_s = {} s must be positive", half_width_s));
  }
  Signal s;
  s.kind_ = Kind::kDoublet;
  const double mid = start_s + half_width_s;
  s.pulses_.push_back({start_s, mid, amplitude});
  s.pulses_.push_back({mid, start_s + 2.0 * half_width_s, -amplitude});
  s.description_ =
      fmt::format("doublet from {} s, half-width {} s, amplitude {}", start_s, half_width_s, amplitude);
  return s;
}

Signal Signal::Series(std::vector<double> time_s, std::vector<double> values) {
  if (time_s.size() != values.size()) {
    throw InputError(fmt::format("series has {} times but {} values; sizes must match",
                                 time_s.size(), values.size()));
  }
  if (time_s.empty()) throw InputError("series is empty; give at least one sample");
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    require_finite_signal(fmt::format("series time_s[{}]", i), time_s[i]);
    require_finite_signal(fmt::format("series value[{}]", i), values[i]);
    if (i > 0 && !(time_s[i] > time_s[i - 1])) {
      throw InputError(fmt::format(
          "series time_s[{}] = {} s is not greater than time_s[{}] = {} s (times must increase)",
          i, time_s[i], i - 1, time_s[i - 1]));
    }
  }
  Signal s;
  s.kind_ = Kind::kSeries;
  s.description_ = fmt::format("series of {} samples on [{}, {}] s", time_s.size(),
                               time_s.front(), time_s.back());
  s.time_s_ = std::move(time_s);
  s.values_ = std::move(values);
  return s;
}

double Signal::value(double t_s) const {
  if (kind_ == Kind::kSeries) {
    if (t_s <= time_s_.front()) return values_.front();
    if (t_s >= time_s_.back()) return values_.back();
    const auto it = std::upper_bound(time_s_.begin(), time_s_.end(), t_s);
    const std::size_t i = static_cast<std::size_t>(it - time_s_.begin());  // time_s_[i-1] <= t < time_s_[i]
    const double w = (t_s - time_s_[i - 1]) / (time_s_[i] - time_s_[i - 1]);
    return values_[i - 1] + w * (values_[i] - values_[i - 1]);
  }
  double v = 0.0;
  for (const Pulse& p : pulses_) {
    if (p.start_s <= t_s && t_s < p.end_s) v += p.amplitude;
  }
  return v;
}

double Signal::left_value(double t_s) const {
  if (kind_ == Kind::kSeries) return value(t_s);  // continuous
  double v = 0.0;
  for (const Pulse& p : pulses_) {
    if (p.start_s < t_s && t_s <= p.end_s) v += p.amplitude;
  }
  return v;
}

std::vector<double> Signal::breakpoints() const {
  std::vector<double> out;
  if (kind_ == Kind::kSeries) {
    out = time_s_;
    return out;
  }
  out.reserve(2 * pulses_.size());
  for (const Pulse& p : pulses_) {
    out.push_back(p.start_s);
    if (std::isfinite(p.end_s)) out.push_back(p.end_s);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ---------------------------------------------------------------- CSV

Signal read_signal_csv(const std::filesystem::path& file, double value_scale) {
  const std::string name = file.string();
  // read_text_file refuses FIFOs, devices and files over 64 MiB.
  std::istringstream in(read_text_file(file));
  std::vector<double> times, values;
  std::string line_text;
  long line = 0;
  bool have_header = false;
  const auto fail = [&](std::string_view detail) {
    throw DataError(fmt::format("input series file '{}' line {}: {}", name, line, detail));
  };
  while (std::getline(in, line_text)) {
    ++line;
    const std::string_view text = trim_spec(line_text);
    if (text.empty() || text.front() == '#') continue;
    const std::vector<std::string_view> fields = split(text, ',');
    if (!have_header) {
      if (fields.size() != 2 || trim_spec(fields[0]) != "time_s" || trim_spec(fields[1]) != "value") {
        fail(fmt::format("expected the header 'time_s,value', found '{}'", text));
      }
      have_header = true;
      continue;
    }
    if (fields.size() != 2) {
      fail(fmt::format("expected 2 columns 'time_s,value', found {} in '{}'", fields.size(), text));
    }
    double t = 0.0, v = 0.0;
    std::string why;
    if (!parse_number(fields[0], t, why)) fail(fmt::format("time_s: {}", why));
    if (!parse_number(fields[1], v, why)) fail(fmt::format("value: {}", why));
    if (!times.empty() && !(t > times.back())) {
      fail(fmt::format("time_s = {} s is not greater than the previous time {} s (times must "
                       "strictly increase)",
                       t, times.back()));
    }
    times.push_back(t);
    values.push_back(v * value_scale);
  }
  if (!have_header) {
    throw DataError(fmt::format("input series file '{}' is empty: expected the header "
                                "'time_s,value' and at least one row",
                                name));
  }
  if (times.empty()) {
    throw DataError(fmt::format("input series file '{}' has a header but no data rows", name));
  }
  Signal s = Signal::Series(std::move(times), std::move(values));
  s.set_description(fmt::format("series from '{}' ({} samples)", name, s.series_time_s().size()));
  return s;
}

// ---------------------------------------------------------------- InputSignals

namespace {
template <class Get>
InputVectord sum_channels(const InputSignals& s, Get get) {
  InputVectord u = InputVectord::Zero();
  for (const Signal& sig : s.elevator) u(InputIndex::kElevator) += get(sig);
  for (const Signal& sig : s.stabilizer) u(InputIndex::kStabilizer) += get(sig);
  for (const Signal& sig : s.thrust) u(InputIndex::kThrust) += get(sig);
  return u;
}
}  // namespace

InputVectord InputSignals::increment_at(double t_s) const {
  return sum_channels(*this, [t_s](const Signal& s) { return s.value(t_s); });
}

InputVectord InputSignals::increment_left_of(double t_s) const {
  return sum_channels(*this, [t_s](const Signal& s) { return s.left_value(t_s); });
}

std::vector<double> InputSignals::discontinuities(double t0_s, double t1_s) const {
  std::vector<double> out;
  for (const auto* list : {&elevator, &stabilizer, &thrust}) {
    for (const Signal& sig : *list) {
      for (const double t : sig.breakpoints()) {
        if (t > t0_s && t < t1_s) out.push_back(t);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<double> InputSignals::jumps(double t0_s, double t1_s) const {
  std::vector<double> out;
  for (const auto* list : {&elevator, &stabilizer, &thrust}) {
    for (const Signal& sig : *list) {
      if (!sig.piecewise_constant()) continue;
      for (const double t : sig.breakpoints()) {
        if (t > t0_s && t < t1_s) out.push_back(t);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool InputSignals::piecewise_constant() const {
  for (const auto* list : {&elevator, &stabilizer, &thrust}) {
    for (const Signal& sig : *list) {
      if (!sig.piecewise_constant()) return false;
    }
  }
  return true;
}

InputSignals parse_input_specs(const std::vector<std::string>& specs,
                               const std::filesystem::path& base_dir) {
  InputSignals signals;
  for (const std::string& spec : specs) SpecParser(spec, base_dir).ParseInto(signals);
  return signals;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/io/mat_export.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/mat_file.h"
#include "aerolpv/version.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;
using units::kRadToDeg;

template <class M>
std::vector<double> flatten_column_major(const std::vector<M>& v) {
  std::vector<double> out;
  out.reserve(v.size() * static_cast<size_t>(M::SizeAtCompileTime));
  for (const M& m : v) out.insert(out.end(), m.data(), m.data() + m.size());  // column-major
  return out;
}

std::vector<std::string> names(const auto& arr) {
  std::vector<std::string> out;
  for (auto s : arr) out.emplace_back(s);
  return out;
}

std::string kind_of(const LpvExportField& f) {
  std::string shape = "scalar";
  if (f.shape.size() == 1) shape = std::to_string(f.shape[0]);
  if (f.shape.size() == 2) shape = fmt::format("{}x{}", f.shape[0], f.shape[1]);
  return fmt::format("{}:{}{}", f.per_point ? "per_point" : "constant", shape, f.logical ? ":logical" : "");
}

}  // namespace

void write_lpv_mat(const LpvExport& e, const fs::path& path, MatVersion version) {
  e.Validate();
  MatFileWriter w(path, fmt::format("MATLAB 5.0 MAT-file, written by aerolpv {}: {} quasi-LPV model", kVersion, e.model),
                  version);
  const size_t na = e.alpha_rad.size(), nv = e.speed_m_s.size(), nh = e.altitude_m.size();
  const size_t nx = kNumStates, nu = kNumInputs;

  w.doubles("A", {nx, nx, na, nv, nh}, flatten_column_major(e.a));
  w.doubles("B", {nx, nu, na, nv, nh}, flatten_column_major(e.b));
  w.doubles("x_eq", {nx, na, nv, nh}, flatten_column_major(e.x_eq));
  w.doubles("u_eq", {nu, na, nv, nh}, flatten_column_major(e.u_eq));
  w.logicals("mask", {na, nv, nh}, e.mask);
  std::vector<double> alpha_deg;
  for (double a : e.alpha_rad) alpha_deg.push_back(a * kRadToDeg);
  w.doubles("alpha_deg", {na, 1}, alpha_deg);
  w.doubles("alpha_rad", {na, 1}, e.alpha_rad);
  w.doubles("speed_m_s", {nv, 1}, e.speed_m_s);
  w.doubles("altitude_m", {nh, 1}, e.altitude_m);
  w.cellstr("state_names", names(kStateNames));
  w.cellstr("state_units", names(kStateUnits));
  w.cellstr("input_names", names(kInputNames));
  w.cellstr("input_units", names(kInputUnits));
  w.cellstr("scheduling_names", {"alpha", "speed", "altitude"});
  w.cellstr("scheduling_units", {"deg", "m/s", "m"});
  w.text("model", e.model);
  w.text("description", e.description);
  w.text("aircraft", e.aircraft);
  w.text("aero", e.aero);
  w.text("aerolpv_version", std::string(kVersion));
  w.text("index_order",
         "A(:,:,i,j,k) at alpha_deg(i), speed_m_s(j), altitude_m(k); per-point fields likewise "
         "(trailing dimensions are the grid)");
  std::vector<std::string> fnames, funits, fdesc, fkinds;
  for (const auto& f : e.fields) {
    fnames.push_back(f.name);
    funits.push_back(f.unit);
    fdesc.push_back(f.description);
    fkinds.push_back(kind_of(f));
  }
  w.cellstr("field_names", fnames);
  w.cellstr("field_units", funits);
  w.cellstr("field_descriptions", fdesc);
  w.cellstr("field_kinds", fkinds);
  for (const auto& f : e.fields) {
    std::vector<size_t> dims;
    for (int s : f.shape) dims.push_back(static_cast<size_t>(s));
    if (f.per_point) {
      dims.insert(dims.end(), {na, nv, nh});
    } else if (dims.empty()) {
      dims = {1, 1};
    } else if (dims.size() == 1) {
      dims.push_back(1);
    }
    if (f.logical) {
      std::vector<uint8_t> flags(f.data.size());
      for (size_t i = 0; i < f.data.size(); ++i) flags[i] = f.data[i] != 0.0 ? 1 : 0;
      w.logicals(f.name, dims, flags);
    } else {
      w.doubles(f.name, dims, f.data);
    }
  }
  w.commit();
}

LpvExport read_lpv_mat(const fs::path& path) {
  MatFileReader r(path, "an export");
  LpvExport e;
  e.model = r.text("model");
  e.description = r.text("description");
  e.aircraft = r.text("aircraft");
  e.aero = r.text("aero");
  e.alpha_rad = r.axis("alpha_rad");
  e.speed_m_s = r.axis("speed_m_s");
  e.altitude_m = r.axis("altitude_m");
  const size_t n = e.size();
  const size_t nx = kNumStates, nu = kNumInputs;
  auto unflatten = [n](const std::vector<double>& d, auto proto) {
    using M = decltype(proto);
    std::vector<M> out(n);
    const auto ne = static_cast<size_t>(M::SizeAtCompileTime);
    for (size_t p = 0; p < n; ++p) out[p] = Eigen::Map<const M>(d.data() + ne * p);
    return out;
  };
  e.a = unflatten(r.doubles("A", nx * nx * n), StateMatrix());
  e.b = unflatten(r.doubles("B", nx * nu * n), InputMatrix());
  e.x_eq = unflatten(r.doubles("x_eq", nx * n), StateVectord());
  e.u_eq = unflatten(r.doubles("u_eq", nu * n), InputVectord());
  for (double m : r.doubles("mask", n)) e.mask.push_back(m != 0.0 ? 1 : 0);
  const auto fnames = r.cellstr("field_names");
  const auto funits = r.cellstr("field_units");
  const auto fdesc = r.cellstr("field_descriptions");
  const auto fkinds = r.cellstr("field_kinds");
  if (funits.size() != fnames.size() || fdesc.size() != fnames.size() || fkinds.size() != fnames.size()) {
    throw DataError(fmt::format("{}: field_names, field_units, field_descriptions, field_kinds differ in length",
                                path.string()));
  }
  for (size_t i = 0; i < fnames.size(); ++i) {
    LpvExportField f;
    f.name = fnames[i];
    f.unit = funits[i];
    f.description = fdesc[i];
    // "per_point:5x3[:logical]" / "constant:scalar"
    const std::string& k = fkinds[i];
    const size_t c1 = k.find(':');
    if (c1 == std::string::npos) throw DataError(fmt::format("{}: field_kinds '{}' is malformed", path.string(), k));
    f.per_point = k.substr(0, c1) == "per_point";
    std::string rest = k.substr(c1 + 1);
    const size_t c2 = rest.find(':');
    f.logical = c2 != std::string::npos && rest.substr(c2 + 1) == "logical";
    const std::string shape = rest.substr(0, c2);
    if (shape != "scalar") {
      const size_t x = shape.find('x');
      try {
        f.shape.push_back(std::stoi(shape.substr(0, x)));
        if (x != std::string::npos) f.shape.push_back(std::stoi(shape.substr(x + 1)));
      } catch (const std::exception&) {
        throw DataError(fmt::format("{}: field_kinds '{}' is malformed", path.string(), k));
      }
    }
    f.data = r.doubles(f.name.c_str(), f.element_count() * (f.per_point ? n : 1));
    e.fields.push_back(std::move(f));
  }
  try {
    e.Validate();
  } catch (const InputError& err) {
    throw DataError(fmt::format("{}: {}", path.string(), err.what()));
  }
  return e;
}

}  // namespace aerolpv

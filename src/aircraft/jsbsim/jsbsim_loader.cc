// SPDX-License-Identifier: Apache-2.0
// The JSBSim aircraft importer: reads the metrics, mass balance, propulsion,
// the elevator's range from the flight controls, and compiles the
// aerodynamics into the expression graph of expr/expression_aero.h.
#include "aerolpv/aircraft/jsbsim_loader.h"

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/expr/graph_builder.h"
#include "function_compiler.h"
#include "properties.h"
#include "xml_file.h"

namespace aerolpv {
namespace fs = std::filesystem;
using jsbsim::XmlFile;
using jsbsim::trimmed_text;
using expr::GraphBuilder;
using expr::Op;

namespace {

fs::path aircraft_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path file = path / (path.filename().string() + ".xml");
    if (!fs::is_regular_file(file, ec)) {
      throw DataError(fmt::format("{}: a JSBSim aircraft directory holds NAME/NAME.xml; {} does not exist",
                                  path.string(), file.string()));
    }
    return file;
  }
  return path;
}

/// JSBSim's search for an engine or thruster file named `name`.
fs::path find_engine_file(const fs::path& aircraft_dir, const std::string& name, const XmlFile& f,
                          const pugi::xml_node& node) {
  std::vector<fs::path> tried;
  for (const fs::path& dir : {aircraft_dir / "Engines", aircraft_dir / "engine", aircraft_dir,
                              aircraft_dir.parent_path().parent_path() / "engine"}) {
    const fs::path p = dir / (name + ".xml");
    tried.push_back(p);
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  std::string list;
  for (const fs::path& p : tried) list += (list.empty() ? "" : ", ") + p.string();
  f.fail(node, fmt::format("engine file '{}' not found (tried {})", name, list));
}

std::string output_of(const pugi::xml_node& n) { return jsbsim::trimmed_text(n.child("output")); }

struct PointMass {
  double mass_kg;
  XmlFile::Location at;
};

struct MassProperties {
  double mass_kg = 0.0;
  double iyy_kg_m2 = 0.0;
  XmlFile::Location cg;
};

/// Empty aircraft, point masses and fuel, combined as JSBSim does: the empty
/// inertia plus every mass as a point about the combined cg.
MassProperties combine(double iyy_empty, const std::vector<PointMass>& masses) {
  MassProperties out;
  double mx = 0.0, mz = 0.0;
  for (const PointMass& p : masses) {
    out.mass_kg += p.mass_kg;
    mx += p.mass_kg * p.at.x_m;
    mz += p.mass_kg * p.at.z_m;
  }
  out.cg.x_m = mx / out.mass_kg;
  out.cg.z_m = mz / out.mass_kg;
  out.iyy_kg_m2 = iyy_empty;
  for (const PointMass& p : masses) {
    const double dx = p.at.x_m - out.cg.x_m, dz = p.at.z_m - out.cg.z_m;
    out.iyy_kg_m2 += p.mass_kg * (dx * dx + dz * dz);
  }
  return out;
}

struct Thruster {
  XmlFile::Location at;
  double pitch_rad = 0.0;
};

struct EngineDeck {
  fs::path file;
  double mil_thrust_n = 0.0;
  double bleed = 0.0;
};

class Importer {
 public:
  Importer(const fs::path& path, const JsbsimConfiguration& config)
      : file_(aircraft_file(path)), config_(config), f_(file_) {}

  Aircraft run();

 private:
  void read_metrics();
  MassProperties read_mass_and_fuel();
  void read_propulsion();
  void read_elevator_range();
  void collect_channel_outputs();
  void compile_aerodynamics();
  int resolve(const std::string& name, const XmlFile& f, const pugi::xml_node& node);
  int axis_sum(const pugi::xml_node& axis, double to_lbf);

  fs::path file_;
  JsbsimConfiguration config_;
  XmlFile f_;
  jsbsim::Metrics metrics_;
  XmlFile::Location aerorp_;
  std::vector<Thruster> thrusters_;
  std::vector<EngineDeck> engines_;
  std::unique_ptr<XmlFile> engine_file_;
  std::vector<PointMass> fuel_;

  GraphBuilder b_;
  std::unique_ptr<jsbsim::FunctionCompiler> compiler_;
  std::map<std::string, pugi::xml_node> functions_;   // named aerodynamic functions
  std::map<std::string, int> resolved_;               // property -> node
  std::vector<std::string> resolving_;                // the chain being resolved (cycle check)
  std::set<std::string> notes_seen_;
  std::vector<std::string> notes_;
  expr::Graph aero_graph_;
  std::set<std::string> channel_outputs_;  // properties the flight controls compute
};

void Importer::read_metrics() {
  const pugi::xml_node m = f_.root().child("metrics");
  if (!m) f_.fail(f_.root(), "has no <metrics>");
  auto required = [&](const char* name) {
    const pugi::xml_node c = m.child(name);
    if (!c) f_.fail(m, fmt::format("has no <{}>", name));
    return c;
  };
  metrics_.wing_area_m2 = f_.area_m2(required("wingarea"));
  metrics_.span_m = f_.length_m(required("wingspan"), "FT");
  metrics_.chord_m = f_.length_m(required("chord"), "FT");
  if (const pugi::xml_node c = m.child("wing_incidence")) metrics_.wing_incidence_rad = f_.angle_rad(c, "DEG");
  if (const pugi::xml_node c = m.child("htailarea")) metrics_.htail_area_m2 = f_.area_m2(c);
  if (const pugi::xml_node c = m.child("htailarm")) metrics_.htail_arm_m = f_.length_m(c, "FT");
  if (const pugi::xml_node c = m.child("vtailarea")) metrics_.vtail_area_m2 = f_.area_m2(c);
  if (const pugi::xml_node c = m.child("vtailarm")) metrics_.vtail_arm_m = f_.length_m(c, "FT");
  for (double v : {metrics_.wing_area_m2, metrics_.span_m, metrics_.chord_m}) {
    if (!(v > 0.0)) f_.fail(m, "wing area, span and chord must be positive");
  }
  bool found = false;
  for (const pugi::xml_node loc : m.children("location")) {
    if (std::string(loc.attribute("name").value()) == "AERORP") {
      aerorp_ = f_.location(loc);
      found = true;
    }
  }
  if (!found) f_.fail(m, "has no <location name=\"AERORP\">");
}

MassProperties Importer::read_mass_and_fuel() {
  const pugi::xml_node mb = f_.root().child("mass_balance");
  if (!mb) f_.fail(f_.root(), "has no <mass_balance>");
  const pugi::xml_node iyy = mb.child("iyy");
  if (!iyy) f_.fail(mb, "has no <iyy>");
  const pugi::xml_node empty = mb.child("emptywt");
  if (!empty) f_.fail(mb, "has no <emptywt>");
  std::vector<PointMass> masses;
  PointMass e{f_.mass_kg(empty), {}};
  bool cg = false;
  for (const pugi::xml_node loc : mb.children("location")) {
    if (std::string(loc.attribute("name").value()) == "CG") {
      e.at = f_.location(loc);
      cg = true;
    }
  }
  if (!cg) f_.fail(mb, "has no <location name=\"CG\">");
  if (!(e.mass_kg > 0.0)) f_.fail(empty, "the empty weight must be positive");
  masses.push_back(e);
  for (const pugi::xml_node pm : mb.children("pointmass")) {
    const pugi::xml_node w = pm.child("weight");
    const pugi::xml_node loc = pm.child("location");
    if (!w || !loc) f_.fail(pm, "needs <weight> and <location>");
    const double kg = f_.mass_kg(w);
    if (kg < 0.0) f_.fail(w, "a point mass cannot be negative");
    if (kg > 0.0) masses.push_back({kg, f_.location(loc)});
  }
  for (const PointMass& p : fuel_) masses.push_back(p);
  const double iyy_empty = f_.inertia_kg_m2(iyy);
  if (!(iyy_empty > 0.0)) f_.fail(iyy, "Iyy must be positive");
  return combine(iyy_empty, masses);
}

void Importer::read_propulsion() {
  const pugi::xml_node prop = f_.root().child("propulsion");
  if (!prop) f_.fail(f_.root(), "has no <propulsion>: aerolpv needs at least one turbine engine");
  const fs::path dir = file_.parent_path();
  std::string first_engine;
  for (const pugi::xml_node eng : prop.children("engine")) {
    const std::string name = eng.attribute("file").value();
    if (name.empty()) f_.fail(eng, "has no file attribute");
    const fs::path path = find_engine_file(dir, name, f_, eng);
    if (first_engine.empty()) {
      first_engine = name;
      engine_file_ = std::make_unique<XmlFile>(path);
      const pugi::xml_node root = engine_file_->root();
      const std::string kind = root.name();
      if (kind != "turbine_engine") {
        engine_file_->fail(root, fmt::format("engine '{}' is a {}; aerolpv supports turbine engines only (piston, "
                                             "turboprop, rocket and electric engines are refused for now)",
                                             name, kind));
      }
    } else if (name != first_engine) {
      f_.fail(eng, fmt::format("engine '{}' differs from the first engine '{}': aerolpv commands one thrust per "
                               "engine for all engines, so they must be alike",
                               name, first_engine));
    }
    const pugi::xml_node th = eng.child("thruster");
    if (!th) f_.fail(eng, "has no <thruster>");
    const std::string th_name = th.attribute("file").value();
    const XmlFile th_file(find_engine_file(dir, th_name, f_, th));
    const std::string th_kind = th_file.root().name();
    if (th_kind != "direct" && th_kind != "nozzle") {
      th_file.fail(th_file.root(), fmt::format("thruster '{}' is a {}; a turbine engine's thruster must be direct or "
                                               "a nozzle",
                                               th_name, th_kind));
    }
    Thruster t;
    const pugi::xml_node loc = th.child("location");
    if (!loc) f_.fail(th, "has no <location>");
    t.at = f_.location(loc);
    if (const pugi::xml_node orient = th.child("orient")) {
      if (const pugi::xml_node pitch = orient.child("pitch")) {
        const pugi::xml_attribute u = orient.attribute("unit");
        t.pitch_rad = u && std::string(u.value()) == "RAD" ? f_.number(pitch) : f_.number(pitch) * units::kDegToRad;
      }
    }
    thrusters_.push_back(t);
  }
  if (thrusters_.empty()) f_.fail(prop, "has no <engine>: aerolpv needs at least one turbine engine");
  for (const pugi::xml_node tank : prop.children("tank")) {
    const pugi::xml_node loc = tank.child("location");
    if (!loc) f_.fail(tank, "has no <location>");
    const pugi::xml_node cap = tank.child("capacity");
    double kg = 0.0;
    if (config_.fuel_fraction) {
      if (!cap) f_.fail(tank, "has no <capacity>, so a fuel fraction cannot be applied");
      kg = *config_.fuel_fraction * f_.mass_kg(cap);
    } else if (const pugi::xml_node c = tank.child("contents")) {
      kg = f_.mass_kg(c);
    }
    if (kg < 0.0) f_.fail(tank, "fuel contents cannot be negative");
    if (kg > 0.0) fuel_.push_back({kg, f_.location(loc)});
  }
}

/// Every element of the flight controls, systems and autopilots, depth first.
std::vector<pugi::xml_node> channel_elements(const XmlFile& f) {
  std::vector<pugi::xml_node> stack, out;
  for (const char* section : {"flight_control", "system", "autopilot"}) {
    for (const pugi::xml_node s : f.root().children(section)) stack.push_back(s);
  }
  while (!stack.empty()) {
    const pugi::xml_node n = stack.back();
    stack.pop_back();
    out.push_back(n);
    for (const pugi::xml_node c : n.children()) {
      if (c.type() == pugi::node_element) stack.push_back(c);
    }
  }
  return out;
}

void Importer::collect_channel_outputs() {
  for (const pugi::xml_node n : channel_elements(f_)) {
    const std::string out = output_of(n);
    if (!out.empty()) channel_outputs_.insert(out);
    const std::string name = n.attribute("name").value();
    if (name.find('/') != std::string::npos) channel_outputs_.insert(name);
  }
}

void Importer::read_elevator_range() {
  // The flight-control component that writes fcs/elevator-pos-rad gives its range.
  for (const pugi::xml_node n : channel_elements(f_)) {
    if (output_of(n) != "fcs/elevator-pos-rad") continue;
    pugi::xml_node range = n.child("range");
    if (!range) range = n.child("clipto");
    if (!range || !range.child("min") || !range.child("max")) continue;
    // aerosurface_scale: the range times the gain.
    const double gain = n.child("gain") ? f_.number(n.child("gain")) : 1.0;
    metrics_.elevator_min_rad = gain * f_.number(range.child("min"));
    metrics_.elevator_max_rad = gain * f_.number(range.child("max"));
    if (!(metrics_.elevator_min_rad < 0.0 && metrics_.elevator_max_rad > 0.0)) {
      f_.fail(range, "the elevator range must span zero");
    }
    return;
  }
  f_.fail(f_.root(), "no flight-control component writes fcs/elevator-pos-rad with a <range> or <clipto>, so the "
                     "elevator's range is unknown");
}

int Importer::resolve(const std::string& name, const XmlFile& f, const pugi::xml_node& node) {
  if (const auto it = resolved_.find(name); it != resolved_.end()) return it->second;
  if (const auto fn = functions_.find(name); fn != functions_.end()) {
    for (const std::string& r : resolving_) {
      if (r == name) {
        std::string chain;
        for (const std::string& c : resolving_) chain += c + " -> ";
        f.fail(node, fmt::format("cyclic function reference: {}{}", chain, name));
      }
    }
    resolving_.push_back(name);
    const int v = compiler_->function(f_, fn->second);
    resolving_.pop_back();
    resolved_[name] = v;
    return v;
  }
  std::optional<jsbsim::MappedProperty> m = jsbsim::standard_property(b_, name, metrics_, config_);
  if (!m && channel_outputs_.count(name)) {
    // Computed by the aircraft's flight controls or systems, which aerolpv
    // does not model: held at zero, and said so.
    notes_.push_back(fmt::format("{} = 0 (computed by the aircraft's flight controls, which are not modelled; "
                                 "give it a value with --set {}=VALUE)",
                                 name, name));
    notes_seen_.insert(name);
    m = jsbsim::MappedProperty{b_.constant(0.0), jsbsim::PropertyKind::kConfiguration, 0.0};
  }
  if (!m) {
    f.fail(node, fmt::format("unknown property '{}' (not a flight variable, metric, configuration item or function "
                             "of the aerodynamics; give it a value with --set {}=VALUE)",
                             name, name));
  }
  if ((m->kind == jsbsim::PropertyKind::kConfiguration || m->kind == jsbsim::PropertyKind::kUserValue) &&
      notes_seen_.insert(name).second) {
    notes_.push_back(fmt::format("{} = {} ({})", name, m->value,
                                 m->kind == jsbsim::PropertyKind::kUserValue ? "given" : "configuration"));
  }
  resolved_[name] = m->node;
  return m->node;
}

int Importer::axis_sum(const pugi::xml_node& axis, double to_lbf) {
  std::vector<int> terms;
  for (const pugi::xml_node c : axis.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string n = c.name();
    if (n == "description" || n == "documentation") continue;
    if (n != "function") f_.fail(c, "is not allowed in an <axis> (functions only)");
    const std::string fname = c.attribute("name").value();
    terms.push_back(fname.empty() ? compiler_->function(f_, c) : resolve(fname, f_, c));
  }
  if (terms.empty()) return b_.constant(0.0);
  const int sum = terms.size() == 1 ? terms[0] : b_.op(Op::kSum, terms);
  return to_lbf == 1.0 ? sum : b_.op(Op::kProduct, {sum, b_.constant(to_lbf)});
}

/// The axis unit's factor to lbf (forces) or lbf ft (moments).
double axis_factor(const XmlFile& f, const pugi::xml_node& axis, bool moment) {
  const pugi::xml_attribute u = axis.attribute("unit");
  if (!u) return 1.0;
  const std::string unit = u.value();
  if (!moment && unit == "LBS") return 1.0;
  if (!moment && unit == "N") return 1.0 / units::kLbfToN;
  if (moment && (unit == "LBSFT" || unit == "FT*LBS" || unit == "LBS*FT")) return 1.0;
  if (moment && (unit == "N*M" || unit == "M*N")) return 1.0 / (units::kLbfToN * units::kFtToM);
  f.fail(axis, fmt::format("unit '{}' is not a {} unit (allowed: {})", unit, moment ? "moment" : "force",
                           moment ? "LBSFT, N*M" : "LBS, N"));
}

void Importer::compile_aerodynamics() {
  const pugi::xml_node aero = f_.root().child("aerodynamics");
  if (!aero) f_.fail(f_.root(), "has no <aerodynamics>");
  compiler_ = std::make_unique<jsbsim::FunctionCompiler>(
      b_, [this](const std::string& name, const XmlFile& f, const pugi::xml_node& node) { return resolve(name, f, node); });
  std::map<std::string, pugi::xml_node> axes;
  auto add_function = [&](const pugi::xml_node& fn) {
    const std::string name = fn.attribute("name").value();
    if (name.empty()) return;
    if (!functions_.emplace(name, fn).second) f_.fail(fn, fmt::format("a second function named '{}'", name));
  };
  for (const pugi::xml_node c : aero.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string n = c.name();
    if (n == "function") {
      add_function(c);
    } else if (n == "axis") {
      const std::string axis = c.attribute("name").value();
      if (!axes.emplace(axis, c).second) f_.fail(c, fmt::format("a second axis '{}'", axis));
      for (const pugi::xml_node fn : c.children("function")) add_function(fn);
    } else if (n == "alphalimits" || n == "hysteresis_limits" || n == "description" || n == "documentation") {
      // Stall hysteresis limits: the model stays unstalled (aero/stall-hyst-norm = 0).
    } else {
      f_.fail(c, "is not supported in <aerodynamics> (function, axis, alphalimits, hysteresis_limits)");
    }
  }
  for (const auto& [name, axis] : axes) {
    static const std::set<std::string> kKnown = {"DRAG", "SIDE", "LIFT", "ROLL", "PITCH", "YAW", "X", "Y", "Z",
                                                 "AXIAL", "NORMAL"};
    if (!kKnown.count(name)) f_.fail(axis, fmt::format("axis '{}' is not one of JSBSim's axes", name));
  }
  auto axis_node = [&](const char* name, bool moment) -> int {
    const auto it = axes.find(name);
    return it == axes.end() ? -1 : axis_sum(it->second, axis_factor(f_, it->second, moment));
  };
  const int alpha = b_.variable(kAeroVariableNames[static_cast<size_t>(AeroVariable::kAlphaRad)]);
  int lift = axis_node("LIFT", false), drag = axis_node("DRAG", false);
  const int x = axis_node("X", false), z = axis_node("Z", false);
  const int axial = axis_node("AXIAL", false), normal = axis_node("NORMAL", false);
  if (lift < 0 && drag < 0 && (x >= 0 || z >= 0 || axial >= 0 || normal >= 0)) {
    // Body axes: X forward (AXIAL = -X), Z down (NORMAL = -Z); lift and drag
    // are their components across and along the airflow.
    const int zero = b_.constant(0.0);
    int fx = x >= 0 ? x : zero, fz = z >= 0 ? z : zero;
    if (axial >= 0) fx = b_.op(Op::kDifference, {fx, axial});
    if (normal >= 0) fz = b_.op(Op::kDifference, {fz, normal});
    const int ca = b_.op(Op::kCos, {alpha}), sa = b_.op(Op::kSin, {alpha});
    lift = b_.op(Op::kDifference, {b_.op(Op::kProduct, {fx, sa}), b_.op(Op::kProduct, {fz, ca})});
    drag = b_.op(Op::kNegate, {b_.op(Op::kSum, {b_.op(Op::kProduct, {fx, ca}), b_.op(Op::kProduct, {fz, sa})})});
  } else if (x >= 0 || z >= 0 || axial >= 0 || normal >= 0) {
    f_.fail(aero, "mixes wind axes (LIFT, DRAG) and body axes (X, Z, AXIAL, NORMAL); aerolpv takes one set");
  }
  if (lift < 0 || drag < 0) f_.fail(aero, "needs LIFT and DRAG axes (or X and Z)");
  const int pitch = axis_node("PITCH", true);
  if (pitch < 0) f_.fail(aero, "needs a PITCH axis");

  const jsbsim::MappedProperty qbar = *jsbsim::standard_property(b_, "aero/qbar-psf", metrics_, config_);
  const double s_ft2 = metrics_.wing_area_m2 / units::kFt2ToM2;
  const double c_ft = metrics_.chord_m * units::kMToFt;
  const int qs = b_.op(Op::kProduct, {qbar.node, b_.constant(s_ft2)});
  const int cl = b_.op(Op::kQuotient, {lift, qs});
  const int cd = b_.op(Op::kQuotient, {drag, qs});
  const int cm = b_.op(Op::kQuotient, {pitch, b_.op(Op::kProduct, {qs, b_.constant(c_ft)})});
  const int adot = b_.variable(kAeroVariableNames[static_cast<size_t>(AeroVariable::kAlphaDotRadS)]);
  const int cl_var = b_.variable(kAeroVariableNames[static_cast<size_t>(AeroVariable::kLiftCoefficient)]);
  auto split = [&](int coefficient, const char* what) {
    if (b_.depends_on(coefficient, cl_var)) {
      f_.fail(aero, fmt::format("the {} reads aero/cl-squared (the lift coefficient): only the drag may", what));
    }
    const expr::AffineCoefficient d = b_.derivative(coefficient, adot);
    if (!d.affine) {
      f_.fail(aero, fmt::format("the {} depends on aero/alphadot through a <{}>; aerolpv solves the alpha-dot loop "
                                "in closed form and needs that dependence affine (sums and products)",
                                what, expr::op_name(d.blocking_op)));
    }
    return std::pair<int, int>{b_.at_zero(coefficient, adot), d.node < 0 ? b_.constant(0.0) : d.node};
  };
  const auto [cl_static, dcl] = split(cl, "lift");
  const auto [cm_static, dcm] = split(cm, "pitching moment");
  std::vector<std::pair<std::string, int>> outputs = {
      {"cl_static", cl_static},          {"cl_controls", b_.constant(0.0)}, {"dcl_dalphadot", dcl},
      {"dcl_dnz", b_.constant(0.0)},     {"cm_static", cm_static},          {"dcm_dalphadot", dcm},
      {"dcm_dnz", b_.constant(0.0)},     {"cd", cd}};
  for (const char* lateral : {"SIDE", "ROLL", "YAW", "Y"}) {
    if (const int n = axis_node(lateral, std::string(lateral) == "ROLL" || std::string(lateral) == "YAW"); n >= 0) {
      outputs.emplace_back(fmt::format("lateral_{}", lateral), n);
    }
  }
  aero_graph_ = std::move(b_).build(std::move(outputs));
}

std::shared_ptr<const ThrustGraphModel> engine_graph(const XmlFile& ef) {
  const pugi::xml_node root = ef.root();
  const pugi::xml_node mil = root.child("milthrust");
  if (!mil) ef.fail(root, "has no <milthrust>");
  const double mil_n = ef.force_n(mil);
  if (!(mil_n > 0.0)) ef.fail(mil, "the military thrust must be positive");
  double bleed = 0.0;
  if (const pugi::xml_node b = root.child("bleed")) bleed = ef.number(b);
  if (bleed < 0.0 || bleed >= 1.0) ef.fail(root.child("bleed"), "bleed must be in [0, 1)");
  GraphBuilder b;
  const int mach = b.variable("mach");
  const int alt = b.variable("altitude_m");
  jsbsim::FunctionCompiler compiler(b, [&](const std::string& name, const XmlFile& f, const pugi::xml_node& node) {
    if (name == "velocities/mach") return mach;
    if (name == "atmosphere/density-altitude" || name == "position/h-sl-ft") {
      return b.op(Op::kProduct, {alt, b.constant(units::kMToFt)});
    }
    f.fail(node, fmt::format("unknown property '{}' in an engine function (mach and density altitude only)", name));
  });
  int idle = -1, milf = -1;
  for (const pugi::xml_node fn : root.children("function")) {
    const std::string n = fn.attribute("name").value();
    if (n == "IdleThrust") idle = compiler.function(ef, fn);
    if (n == "MilThrust") milf = compiler.function(ef, fn);
  }
  if (idle < 0 || milf < 0) ef.fail(root, "needs the functions IdleThrust and MilThrust");
  // JSBSim's turbine: idle = F_mil I, at full throttle F_mil I + (F_mil - F_mil I) M, both times (1 - bleed).
  const int f_idle = b.op(Op::kProduct, {b.constant(mil_n), idle});
  const int keep = b.constant(1.0 - bleed);
  const int idle_n = b.op(Op::kProduct, {f_idle, keep});
  const int max_n = b.op(Op::kProduct, {b.op(Op::kSum, {f_idle, b.op(Op::kProduct, {b.op(Op::kDifference, {b.constant(mil_n), f_idle}), milf})}), keep});
  ThrustGraph g;
  g.graph = std::move(b).build({{"idle_n", idle_n}, {"max_n", max_n}});
  for (const auto& [name, r] : compiler.table_ranges()) g.ranges[name] = {r.lo, r.hi};
  return std::make_shared<const ThrustGraphModel>(std::move(g));
}

Aircraft Importer::run() {
  if (std::string(f_.root().name()) != "fdm_config") {
    f_.fail(f_.root(), "is not a JSBSim aircraft (the root element must be <fdm_config>)");
  }
  read_metrics();
  read_propulsion();
  read_elevator_range();
  collect_channel_outputs();
  const MassProperties mass = read_mass_and_fuel();
  compile_aerodynamics();

  Aircraft ac;
  AircraftParams& p = ac.params;
  p.name = f_.root().attribute("name").value();
  if (p.name.empty()) p.name = file_.stem().string();
  p.wing_area_m2 = metrics_.wing_area_m2;
  p.mean_chord_m = metrics_.chord_m;
  p.span_m = metrics_.span_m;
  p.alpha_w_offset_rad = 0.0;
  // The moment reference: fore-aft as a fraction of the chord (xcg_mac minus
  // moment_reference_mac), vertical in metres (structural x aft, z up).
  p.moment_reference_mac = 0.0;
  p.xcg_mac = (mass.cg.x_m - aerorp_.x_m) / metrics_.chord_m;
  p.moment_reference_below_cg_m = mass.cg.z_m - aerorp_.z_m;
  p.mass_kg = mass.mass_kg;
  p.iyy_kg_m2 = mass.iyy_kg_m2;
  p.engines = static_cast<int>(thrusters_.size());
  double arm = 0.0, sin_sum = 0.0, cos_sum = 0.0;
  for (const Thruster& t : thrusters_) {
    const double dx = mass.cg.x_m - t.at.x_m, dz = mass.cg.z_m - t.at.z_m;
    arm += dz * std::cos(t.pitch_rad) + dx * std::sin(t.pitch_rad);
    sin_sum += std::sin(t.pitch_rad);
    cos_sum += std::cos(t.pitch_rad);
  }
  p.thrust_arm_m = arm / static_cast<double>(thrusters_.size());
  p.thrust_inclination_rad = std::atan2(sin_sum, cos_sum);

  const std::shared_ptr<const ThrustGraphModel> thrust = engine_graph(*engine_file_);
  ac.propulsion = thrust;
  p.sls_thrust_per_engine_n = engine_file_->force_n(engine_file_->root().child("milthrust"));

  auto aero = std::make_shared<ExpressionAero>(std::move(aero_graph_), "JSBSim file " + f_.path().filename().string());
  ac.effectors.stabilizer = aero->reads(AeroVariable::kStabilizerRad);

  AircraftLimits& l = ac.limits;
  l.elevator_min_rad = metrics_.elevator_min_rad;
  l.elevator_max_rad = metrics_.elevator_max_rad;
  l.stabilizer_min_rad = 0.0;
  l.stabilizer_max_rad = 0.0;
  // The data's range: the narrowest table breakpoints of each flight variable.
  const auto& ranges = compiler_->table_ranges();
  l.alpha_min_rad = -30.0 * units::kDegToRad;
  l.alpha_max_rad = 30.0 * units::kDegToRad;
  bool alpha_from_data = false;
  for (const auto& [name, scale] : {std::pair<std::string, double>{"aero/alpha-rad", 1.0},
                                    std::pair<std::string, double>{"aero/alpha-deg", units::kDegToRad}}) {
    if (const auto it = ranges.find(name); it != ranges.end()) {
      if (!alpha_from_data) {
        l.alpha_min_rad = it->second.lo * scale;
        l.alpha_max_rad = it->second.hi * scale;
      } else {
        l.alpha_min_rad = std::max(l.alpha_min_rad, it->second.lo * scale);
        l.alpha_max_rad = std::min(l.alpha_max_rad, it->second.hi * scale);
      }
      alpha_from_data = true;
    }
  }
  // A side on which every alpha table is flat keeps the +-30 deg default.
  if (!std::isfinite(l.alpha_min_rad)) l.alpha_min_rad = -30.0 * units::kDegToRad;
  if (!std::isfinite(l.alpha_max_rad)) l.alpha_max_rad = 30.0 * units::kDegToRad;
  // Mach and altitude: every table's breakpoints (aerodynamics and engine),
  // inside the atmosphere model's range.
  std::vector<std::pair<std::string, std::pair<double, double>>> all(thrust->thrust().ranges.begin(), thrust->thrust().ranges.end());
  for (const auto& [name, r] : ranges) all.push_back({name, {r.lo, r.hi}});
  l.mach_min = 0.0;
  l.mach_max = std::numeric_limits<double>::infinity();
  l.altitude_min_m = IsaConstants::kMinAltitudeM;
  l.altitude_max_m = IsaConstants::kMaxAltitudeM;
  for (const auto& [name, r] : all) {
    if (name == "velocities/mach") {
      l.mach_min = std::max(l.mach_min, r.first);
      l.mach_max = std::min(l.mach_max, r.second);
    }
    if (name == "atmosphere/density-altitude") {
      l.altitude_min_m = std::max(l.altitude_min_m, r.first * units::kFtToM);
      l.altitude_max_m = std::min(l.altitude_max_m, r.second * units::kFtToM);
    }
  }
  if (!std::isfinite(l.mach_max)) {
    l.mach_max = 1.0;
    notes_.push_back("no table reads the Mach number: the Mach range is set to [0, 1]");
  }

  // The lateral axes at beta = p = r = 0 and zero lateral controls: report
  // what does not vanish (the longitudinal model leaves it out).
  const expr::Graph& g = aero->graph();
  {
    const double alpha0 = 0.05, speed = 150.0, h = 3000.0;
    const AtmosphereState<double> atm = isa(h);
    const std::vector<double> v = aero->evaluate_all(
        {alpha0, 0.0, speed, h, speed / atm.speed_of_sound_m_s, 0.0, 0.0, atm.density_kg_m3});
    for (const auto& [name, node] : g.outputs()) {
      if (name.rfind("lateral_", 0) != 0) continue;
      const double value = v[static_cast<size_t>(node)];
      if (std::abs(value) > 1e-9) {
        notes_.push_back(fmt::format("axis {} is {:.6g} (lbf or lbf ft) at beta = p = r = 0 (alpha 2.86 deg, "
                                     "150 m/s, 3000 m): left out of the longitudinal model",
                                     name.substr(8), value));
      }
    }
  }
  if (!alpha_from_data) notes_.push_back("no table reads alpha: the alpha range is set to +-30 deg");
  notes_.push_back(fmt::format("mass {:.1f} kg, Iyy {:.6g} kg m^2, cg {:.4f} m aft and {:.4f} m above the "
                               "structural origin",
                               mass.mass_kg, mass.iyy_kg_m2, mass.cg.x_m, mass.cg.z_m));
  ac.aero = std::move(aero);
  ac.import_notes = std::move(notes_);
  ac.data_dir = file_.string();
  return ac;
}

}  // namespace

Aircraft load_jsbsim_aircraft(const fs::path& path, const JsbsimConfiguration& configuration) {
  if (configuration.fuel_fraction && !(*configuration.fuel_fraction >= 0.0 && *configuration.fuel_fraction <= 1.0)) {
    throw InputError(fmt::format("fuel fraction {} is outside [0, 1]", *configuration.fuel_fraction));
  }
  for (const auto& [name, value] : configuration.properties) {
    if (!std::isfinite(value)) throw InputError(fmt::format("property {} = {} is not finite", name, value));
  }
  Importer importer(path, configuration);
  return importer.run();
}

bool is_jsbsim_aircraft_path(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    return !fs::exists(path / "aircraft.json", ec) && fs::exists(path / (path.filename().string() + ".xml"), ec);
  }
  return path.extension() == ".xml";
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
//
// jsbsim_reference: JSBSim reference data for aerolpv's JSBSim loader
// (issue 23, sections 3 and 5). Our own small driver against JSBSim's C++
// API; it is never built by aerolpv's CMake or CI (see README.md).
//
// For each aircraft of a scratch tree made by make_scratch.py it writes
//   OUT/NAME/trim.csv     one row per (V, h, weight) point: FGTrim
//                         tLongitudinal, level flight, and every aero/*,
//                         forces/*, moments/* property at the trim;
//   OUT/NAME/points.csv   point evaluations at off-trim states (no trim);
//   OUT/NAME/step_<point>.csv  60 s from each trim with an elevator step;
//   OUT/NAME/timing.csv   load, cold-trim and 60-s run times.
//
// Usage: jsbsim_reference --root SCRATCH --points points.csv --out DIR
//          [--aircraft NAME]... [--write-hz 10] [--early-s 10]
//          [--write-hz-late 1] [--trim-reps 21]
//          [--run-reps 3] [--dt 0.0083333333333333]

#include <FGFDMExec.h>
#include <initialization/FGInitialCondition.h>
#include <initialization/FGTrim.h>
#include <models/FGAuxiliary.h>
#include <models/FGFCS.h>
#include <models/FGPropulsion.h>
#include <models/propulsion/FGEngine.h>
#include <models/propulsion/FGTank.h>
#include <simgear/props/props.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kLbfToN = 4.4482216152605;

struct Point {
  std::string aircraft, name, note;
  double h_ft = 0, vtrue_kts = 0, fuel_fraction = 0, step_deg = -1, window_s = 60;
};

struct Options {
  fs::path root, points_file, out;
  std::vector<std::string> aircraft;
  double write_hz = 10.0;      // sampling of the step runs up to early_s
  double write_hz_late = 1.0;  // and after it
  double early_s = 10.0;
  int trim_reps = 21;
  int run_reps = 3;
  double dt = 1.0 / 120.0;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(s);
  while (std::getline(is, cur, sep)) out.push_back(cur);
  return out;
}

std::vector<Point> read_points(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  std::getline(in, line);  // header
  std::vector<Point> pts;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto f = split(line, ',');
    if (f.size() < 7) throw std::runtime_error("bad line in points file: " + line);
    Point p;
    p.aircraft = f[0];
    p.name = f[1];
    p.h_ft = std::stod(f[2]);
    p.vtrue_kts = std::stod(f[3]);
    p.fuel_fraction = std::stod(f[4]);
    p.step_deg = std::stod(f[5]);
    p.window_s = std::stod(f[6]);
    if (f.size() > 7) p.note = f[7];
    pts.push_back(p);
  }
  return pts;
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

// Leaf properties (name relative to JSBSim's root, simplified indices) of the
// given subtrees.
void collect(SGPropertyNode* node, const std::string& prefix,
             std::vector<std::pair<std::string, SGPropertyNode*>>& out) {
  for (int i = 0; i < node->nChildren(); ++i) {
    SGPropertyNode* c = node->getChild(i);
    std::string name = prefix + c->getDisplayName(true);
    if (c->nChildren() > 0) {
      collect(c, name + "/", out);
    } else if (c->getType() != simgear::props::NONE &&
               c->getType() != simgear::props::STRING &&
               c->getType() != simgear::props::UNSPECIFIED) {
      out.emplace_back(name, c);
    }
  }
}

std::vector<std::pair<std::string, SGPropertyNode*>> subtree_props(
    JSBSim::FGFDMExec& fdm, const std::vector<std::string>& roots) {
  std::vector<std::pair<std::string, SGPropertyNode*>> out;
  SGPropertyNode* root = fdm.GetPropertyManager()->GetNode();
  for (const auto& r : roots) {
    SGPropertyNode* n = root->getNode(r.c_str());
    if (n) collect(n, r + "/", out);
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

// A table whose columns are fixed by the first row. With drop_zero, property
// columns (names holding '/') that are exactly 0 in every row are left out
// and named in ZERO_LIST (a shared "file,column" list), to keep the committed
// fixtures small.
class Csv {
 public:
  Csv(const fs::path& p, bool drop_zero = false, std::ofstream* zero_list = nullptr)
      : path_(p), drop_zero_(drop_zero), zero_list_(zero_list) {}
  ~Csv() { flush(); }
  void row(const std::vector<std::pair<std::string, std::string>>& cells) {
    if (cols_.empty())
      for (const auto& c : cells) cols_.push_back(c.first);
    std::map<std::string, std::string> m(cells.begin(), cells.end());
    std::vector<std::string> r;
    for (const auto& c : cols_) {
      auto it = m.find(c);
      r.push_back(it == m.end() ? "" : it->second);
    }
    rows_.push_back(std::move(r));
  }
  void flush() {
    if (flushed_) return;
    flushed_ = true;
    std::ofstream out(path_);
    if (!out) throw std::runtime_error("cannot write " + path_.string());
    std::vector<bool> keep(cols_.size(), true);
    for (size_t j = 0; j < cols_.size(); ++j) {
      if (!drop_zero_ || cols_[j].find('/') == std::string::npos) continue;
      bool all_zero = true;
      for (const auto& r : rows_)
        if (r[j] != "0" && r[j] != "-0") all_zero = false;
      if (all_zero && !rows_.empty()) {
        keep[j] = false;
        if (zero_list_)
          *zero_list_ << path_.filename().string() << "," << cols_[j] << "\n";
      }
    }
    bool first = true;
    for (size_t j = 0; j < cols_.size(); ++j)
      if (keep[j]) { out << (first ? "" : ",") << cols_[j]; first = false; }
    out << "\n";
    for (const auto& r : rows_) {
      first = true;
      for (size_t j = 0; j < cols_.size(); ++j)
        if (keep[j]) { out << (first ? "" : ",") << r[j]; first = false; }
      out << "\n";
    }
  }

 private:
  fs::path path_;
  bool drop_zero_;
  std::ofstream* zero_list_;
  std::vector<std::string> cols_;
  std::vector<std::vector<std::string>> rows_;
  bool flushed_ = false;
};

std::unique_ptr<JSBSim::FGFDMExec> load(const Options& o, const std::string& name) {
  auto fdm = std::make_unique<JSBSim::FGFDMExec>();
  fdm->SetRootDir(SGPath(o.root.string()));
  fdm->SetAircraftPath(SGPath("aircraft"));
  fdm->SetEnginePath(SGPath("engine"));
  fdm->SetSystemsPath(SGPath("systems"));
  if (!fdm->LoadModel(name)) throw std::runtime_error("JSBSim cannot load " + name);
  fdm->Setdt(o.dt);
  return fdm;
}

// The fixed configuration of every reference run (README: "differences
// removed").
void configure(JSBSim::FGFDMExec& fdm) {
  fdm.SetPropertyValue("simulation/gravity-model", 0);  // GM/r^2, no J2
  fdm.SetPropertyValue("propulsion/fuel_freeze", 1);    // no fuel burn
  fdm.SetPropertyValue("gear/gear-cmd-norm", 0);
  fdm.SetPropertyValue("gear/gear-pos-norm", 0);        // gear up
  fdm.SetPropertyValue("fcs/flap-cmd-norm", 0);
  fdm.SetPropertyValue("fcs/flap-pos-deg", 0);          // flaps 0
  fdm.SetPropertyValue("fcs/speedbrake-cmd-norm", 0);
  fdm.SetPropertyValue("fcs/speedbrake-pos-norm", 0);
  fdm.SetPropertyValue("fcs/spoiler-cmd-norm", 0);
  fdm.SetPropertyValue("fcs/spoiler-pos-norm", 0);
  fdm.SetPropertyValue("fcs/aileron-cmd-norm", 0);
  fdm.SetPropertyValue("fcs/rudder-cmd-norm", 0);
  fdm.SetPropertyValue("fcs/roll-trim-cmd-norm", 0);
  fdm.SetPropertyValue("fcs/yaw-trim-cmd-norm", 0);
}

void set_fuel(JSBSim::FGFDMExec& fdm, double fraction) {
  auto prop = fdm.GetPropulsion();
  for (size_t i = 0; i < prop->GetNumTanks(); ++i) {
    auto tank = prop->GetTank(static_cast<unsigned>(i));
    tank->SetContents(fraction * tank->GetCapacity());
  }
}

struct State {  // an initial condition for point evaluations
  double h_ft, vt_fps, alpha_rad, theta_rad, q_rps;
  double elevator_cmd, pitch_trim_cmd, throttle;
  double fuel_fraction;
};

void apply_ic(JSBSim::FGFDMExec& fdm, double h_ft, double vt_fps, double gamma_rad,
              double alpha_rad, double q_rps) {
  auto ic = fdm.GetIC();
  ic->SetLatitudeDegIC(0.0);
  ic->SetLongitudeDegIC(0.0);
  ic->SetTerrainElevationFtIC(0.0);
  ic->SetAltitudeASLFtIC(h_ft);
  ic->SetPsiDegIC(0.0);
  ic->SetPhiRadIC(0.0);
  ic->SetBetaRadIC(0.0);
  ic->SetWindNEDFpsIC(0.0, 0.0, 0.0);
  ic->SetVtrueFpsIC(vt_fps);
  ic->SetFlightPathAngleRadIC(gamma_rad);
  ic->SetAlphaRadIC(alpha_rad);
  ic->SetPRadpsIC(0.0);
  ic->SetQRadpsIC(q_rps);
  ic->SetRRadpsIC(0.0);
}

void start_engines(JSBSim::FGFDMExec& fdm) {
  fdm.SetPropertyValue("propulsion/set-running", -1);
}

double prop(JSBSim::FGFDMExec& fdm, const std::string& n) { return fdm.GetPropertyValue(n); }

// Scalar columns written for every trim point and point evaluation.
std::vector<std::pair<std::string, std::string>> common_cells(JSBSim::FGFDMExec& fdm) {
  std::vector<std::pair<std::string, std::string>> c;
  auto add = [&](const std::string& col, double v) { c.emplace_back(col, fmt(v)); };
  add("alpha_rad", prop(fdm, "aero/alpha-rad"));
  add("alpha_deg", prop(fdm, "aero/alpha-deg"));
  add("alphadot_rad_s", prop(fdm, "aero/alphadot-rad_sec"));
  add("beta_rad", prop(fdm, "aero/beta-rad"));
  add("theta_rad", prop(fdm, "attitude/theta-rad"));
  add("theta_deg", prop(fdm, "attitude/theta-deg"));
  add("gamma_rad", prop(fdm, "flight-path/gamma-rad"));
  add("q_rad_s", prop(fdm, "velocities/q-rad_sec"));
  add("q_aero_rad_s", prop(fdm, "velocities/q-aero-rad_sec"));
  add("vt_fps", prop(fdm, "velocities/vt-fps"));
  add("vt_mps", prop(fdm, "velocities/vt-fps") * 0.3048);
  add("vtrue_kts", prop(fdm, "velocities/vtrue-kts"));
  add("vc_kts", prop(fdm, "velocities/vc-kts"));
  add("u_fps", prop(fdm, "velocities/u-fps"));
  add("w_fps", prop(fdm, "velocities/w-fps"));
  add("mach", prop(fdm, "velocities/mach"));
  add("qbar_psf", prop(fdm, "aero/qbar-psf"));
  add("h_sl_ft", prop(fdm, "position/h-sl-ft"));
  add("h_agl_ft", prop(fdm, "position/h-agl-ft"));
  add("h_b_mac_ft", prop(fdm, "aero/h_b-mac-ft"));
  add("rho_slug_ft3", prop(fdm, "atmosphere/rho-slugs_ft3"));
  add("T_R", prop(fdm, "atmosphere/T-R"));
  add("P_psf", prop(fdm, "atmosphere/P-psf"));
  add("a_fps", prop(fdm, "atmosphere/a-fps"));
  add("density_altitude_ft", prop(fdm, "atmosphere/density-altitude"));
  add("gravity_ft_s2", prop(fdm, "accelerations/gravity-ft_sec2"));
  add("elevator_cmd_norm", prop(fdm, "fcs/elevator-cmd-norm"));
  add("pitch_trim_cmd_norm", prop(fdm, "fcs/pitch-trim-cmd-norm"));
  add("elevator_pos_rad", prop(fdm, "fcs/elevator-pos-rad"));
  add("elevator_pos_deg", prop(fdm, "fcs/elevator-pos-deg"));
  add("elevator_pos_norm_cmd", prop(fdm, "fcs/ref-pitch-sum"));
  add("gear_pos_norm", prop(fdm, "gear/gear-pos-norm"));
  add("flap_pos_deg", prop(fdm, "fcs/flap-pos-deg"));
  add("flap_pos_norm", prop(fdm, "fcs/flap-pos-norm"));
  add("speedbrake_pos_norm", prop(fdm, "fcs/speedbrake-pos-norm"));
  add("spoiler_pos_norm", prop(fdm, "fcs/spoiler-pos-norm"));
  auto pr = fdm.GetPropulsion();
  const unsigned ne = static_cast<unsigned>(pr->GetNumEngines());
  add("n_engines", ne);
  for (unsigned i = 0; i < ne; ++i) {
    std::string e = "propulsion/engine[" + std::to_string(i) + "]/";
    std::string s = std::to_string(i);
    add("throttle_cmd_" + s, prop(fdm, "fcs/throttle-cmd-norm[" + s + "]"));
    add("throttle_pos_" + s, prop(fdm, "fcs/throttle-pos-norm[" + s + "]"));
    add("thrust_lbf_" + s, prop(fdm, e + "thrust-lbs"));
    add("thrust_N_" + s, prop(fdm, e + "thrust-lbs") * kLbfToN);
    add("n1_" + s, prop(fdm, e + "n1"));
    add("n2_" + s, prop(fdm, e + "n2"));
  }
  add("weight_lbs", prop(fdm, "inertia/weight-lbs"));
  add("mass_slug", prop(fdm, "inertia/mass-slugs"));
  add("mass_kg", prop(fdm, "inertia/mass-slugs") * 14.593902937206364);
  add("empty_weight_lbs", prop(fdm, "inertia/empty-weight-lbs"));
  add("fuel_lbs", prop(fdm, "propulsion/total-fuel-lbs"));
  add("cg_x_in", prop(fdm, "inertia/cg-x-in"));
  add("cg_y_in", prop(fdm, "inertia/cg-y-in"));
  add("cg_z_in", prop(fdm, "inertia/cg-z-in"));
  add("ixx_slug_ft2", prop(fdm, "inertia/ixx-slugs_ft2"));
  add("iyy_slug_ft2", prop(fdm, "inertia/iyy-slugs_ft2"));
  add("izz_slug_ft2", prop(fdm, "inertia/izz-slugs_ft2"));
  add("ixz_slug_ft2", prop(fdm, "inertia/ixz-slugs_ft2"));
  add("udot_ft_s2", prop(fdm, "accelerations/udot-ft_sec2"));
  add("wdot_ft_s2", prop(fdm, "accelerations/wdot-ft_sec2"));
  add("qdot_rad_s2", prop(fdm, "accelerations/qdot-rad_sec2"));
  return c;
}

void add_subtrees(JSBSim::FGFDMExec& fdm, const std::vector<std::string>& roots,
                  std::vector<std::pair<std::string, std::string>>& cells) {
  for (auto& [name, node] : subtree_props(fdm, roots))
    cells.emplace_back(name, fmt(node->getDoubleValue()));
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Wall-clock and thread CPU time of one timed section.
struct Span {
  double wall = 0, cpu = 0;
};

template <class F>
Span measure(F&& f) {
  const double c0 = thread_cpu_s();
  const auto t0 = Clock::now();
  f();
  const auto t1 = Clock::now();
  const double c1 = thread_cpu_s();
  return {std::chrono::duration<double>(t1 - t0).count(), c1 - c0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct TrimResult {
  bool ok = false;
  double alpha, theta, pitch_trim, throttle, elevator_pos_rad, vt_fps;
  std::vector<double> times_s;
};

// Trim: IC, RunIC, engines running, FGTrim tLongitudinal from its own
// mid-range start. Only DoTrim is timed (a cold trim when the model is freshly
// loaded, as in the timing loop).
bool trim_once(JSBSim::FGFDMExec& fdm, const Point& p, Span* span) {
  configure(fdm);
  set_fuel(fdm, p.fuel_fraction);
  fdm.SetPropertyValue("fcs/elevator-cmd-norm", 0);
  fdm.SetPropertyValue("fcs/pitch-trim-cmd-norm", 0);
  apply_ic(fdm, p.h_ft, p.vtrue_kts * 1.6878098571011957, 0.0, 2.0 * kDeg, 0.0);
  if (!fdm.RunIC()) return false;
  start_engines(fdm);
  JSBSim::FGTrim trim(&fdm, JSBSim::tLongitudinal);
  bool ok = false;
  Span sp = measure([&] { ok = trim.DoTrim(); });
  if (span) *span = sp;
  return ok;
}

struct StepRow {
  double t, alpha, q, vt, theta, h, de_rad, mach, qbar;
  std::vector<double> thrust;
};

// 60 s (or window_s) from the current (trimmed) state with an elevator step at
// t = 1 s. Returns the time of the loop (in-memory sampling included).
Span step_run(JSBSim::FGFDMExec& fdm, const Point& p, double dcmd, const Options& o,
                std::vector<StepRow>* rows) {
  const double dt = o.dt;
  const double cmd0 = prop(fdm, "fcs/elevator-cmd-norm");
  const long n_steps = std::lround(p.window_s / dt);
  const long stride = std::max(1L, std::lround(1.0 / (o.write_hz * dt)));
  const long stride_late = std::max(1L, std::lround(1.0 / (o.write_hz_late * dt)));
  const long n_early = std::lround(o.early_s / dt);
  const unsigned ne = static_cast<unsigned>(fdm.GetPropulsion()->GetNumEngines());
  std::vector<JSBSim::FGEngine*> eng;
  for (unsigned i = 0; i < ne; ++i) eng.push_back(fdm.GetPropulsion()->GetEngine(i).get());
  auto sample = [&](double t) {
    if (!rows) return;
    StepRow r;
    r.t = t;
    r.alpha = prop(fdm, "aero/alpha-rad");
    r.q = prop(fdm, "velocities/q-rad_sec");
    r.vt = prop(fdm, "velocities/vt-fps");
    r.theta = prop(fdm, "attitude/theta-rad");
    r.h = prop(fdm, "position/h-sl-ft");
    r.de_rad = prop(fdm, "fcs/elevator-pos-rad");
    r.mach = prop(fdm, "velocities/mach");
    r.qbar = prop(fdm, "aero/qbar-psf");
    for (auto* e : eng) r.thrust.push_back(e->GetThrust());
    rows->push_back(std::move(r));
  };
  return measure([&] {
    sample(0.0);
    for (long n = 1; n <= n_steps; ++n) {
      const double t = static_cast<double>(n) * dt;
      fdm.SetPropertyValue("fcs/elevator-cmd-norm", t >= 1.0 - 1e-9 ? cmd0 + dcmd : cmd0);
      fdm.Run();
      if (n % (n <= n_early ? stride : stride_late) == 0) sample(t);
    }
  });
}

void write_step(const fs::path& file, const std::vector<StepRow>& rows, unsigned ne) {
  std::ofstream o(file);
  o << "t_s,alpha_rad,q_rad_s,vt_fps,theta_rad,h_ft,elevator_pos_rad,mach,qbar_psf";
  for (unsigned i = 0; i < ne; ++i) o << ",thrust_lbf_" << i;
  o << "\n";
  char buf[64];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%.4f", r.t);
    o << buf;
    for (double v : {r.alpha, r.q, r.vt, r.theta, r.h, r.de_rad, r.mach, r.qbar}) {
      std::snprintf(buf, sizeof buf, ",%.8g", v);
      o << buf;
    }
    for (double v : r.thrust) {
      std::snprintf(buf, sizeof buf, ",%.8g", v);
      o << buf;
    }
    o << "\n";
  }
}

// Point evaluation at a given state (no trim): IC, RunIC, engines running and
// spooled to the steady state for the throttle, then extra frozen passes
// (dt = 0) so that alphadot and aero/cl-squared (both taken from the previous
// pass) are consistent with the state. Returns the change of alphadot over
// the last pass.
double evaluate(JSBSim::FGFDMExec& fdm, const State& s) {
  configure(fdm);
  set_fuel(fdm, s.fuel_fraction);
  fdm.SetPropertyValue("fcs/elevator-cmd-norm", s.elevator_cmd);
  fdm.SetPropertyValue("fcs/pitch-trim-cmd-norm", s.pitch_trim_cmd);
  for (unsigned i = 0; i < fdm.GetPropulsion()->GetNumEngines(); ++i)
    fdm.GetFCS()->SetThrottleCmd(static_cast<int>(i), s.throttle);
  apply_ic(fdm, s.h_ft, s.vt_fps, s.theta_rad - s.alpha_rad, s.alpha_rad, s.q_rps);
  fdm.RunIC();
  start_engines(fdm);
  fdm.GetPropulsion()->GetSteadyState();
  fdm.SuspendIntegration();
  double last = 0, change = 0;
  for (int k = 0; k < 8; ++k) {
    fdm.Run();
    double ad = prop(fdm, "aero/alphadot-rad_sec");
    change = std::fabs(ad - last);
    last = ad;
  }
  fdm.ResumeIntegration();
  return change;
}

void timing_row(Csv& csv, const std::string& what, const std::string& point,
                const std::vector<Span>& spans, bool ok) {
  std::vector<double> wall, cpu;
  for (const auto& sp : spans) {
    wall.push_back(sp.wall);
    cpu.push_back(sp.cpu);
  }
  csv.row({{"what", what}, {"point", point}, {"reps", std::to_string(spans.size())},
           {"median_s", fmt(median(wall))},
           {"min_s", fmt(*std::min_element(wall.begin(), wall.end()))},
           {"max_s", fmt(*std::max_element(wall.begin(), wall.end()))},
           {"cpu_median_s", fmt(median(cpu))},
           {"cpu_min_s", fmt(*std::min_element(cpu.begin(), cpu.end()))},
           {"ok", ok ? "1" : "0"}});
}

void run_aircraft(const Options& o, const std::string& name, const std::vector<Point>& pts) {
  fs::path dir = o.out / name;
  fs::create_directories(dir);

  std::ofstream zero_list(dir / "zero_columns.csv");
  zero_list << "file,column\n";
  Csv trim_csv(dir / "trim.csv", true, &zero_list);
  Csv point_csv(dir / "points.csv", true, &zero_list);
  Csv timing_csv(dir / "timing.csv");
  Csv steps_csv(dir / "steps.csv");

  // Load time: fresh FGFDMExec and LoadModel (parsing every XML file).
  std::vector<Span> load_spans;
  std::unique_ptr<JSBSim::FGFDMExec> fdm;
  for (int r = 0; r < 11; ++r) load_spans.push_back(measure([&] { fdm = load(o, name); }));
  timing_row(timing_csv, "load", "", load_spans, true);
  const unsigned ne = static_cast<unsigned>(fdm->GetPropulsion()->GetNumEngines());
  const bool verbose = std::getenv("JSBSIM_REFERENCE_VERBOSE") != nullptr;

  for (const auto& p : pts) {
    bool ok = true;
    double alpha_spread = 0, alpha_first = NAN;
    auto check = [&](bool okr, int r) {
      ok = ok && okr;
      double a = prop(*fdm, "aero/alpha-rad");
      if (r == 0) alpha_first = a;
      alpha_spread = std::max(alpha_spread, std::fabs(a - alpha_first));
    };
    // Cold trim: each repetition on a freshly loaded model (nothing carried
    // over from an earlier trim: engine spool state, FCS, integrator history).
    std::vector<Span> cold;
    for (int r = 0; r < o.trim_reps; ++r) {
      fdm = load(o, name);
      Span sp;
      bool okr = trim_once(*fdm, p, &sp);
      cold.push_back(sp);
      check(okr, r);
      if (verbose) std::cerr << "  cold trim " << r << ": " << sp.wall * 1e3 << " ms\n";
    }
    // FGTrim restarted on the same model (the usual way a JSBSim user trims
    // again): the engines start from the previous trim's spool state.
    std::vector<Span> again;
    for (int r = 0; r < o.trim_reps; ++r) {
      Span sp;
      bool okr = trim_once(*fdm, p, &sp);
      again.push_back(sp);
      check(okr, r + 1);
    }
    timing_row(timing_csv, "trim_cold", p.name, cold, ok);
    timing_row(timing_csv, "trim_same_model", p.name, again, ok);

    // The trimmed state (the last repetition; all repetitions agree to
    // alpha_spread).
    auto cells = std::vector<std::pair<std::string, std::string>>{
        {"point", p.name}, {"trim_ok", ok ? "1" : "0"},
        {"set_h_ft", fmt(p.h_ft)}, {"set_vtrue_kts", fmt(p.vtrue_kts)},
        {"set_fuel_fraction", fmt(p.fuel_fraction)},
        {"trim_reps_alpha_spread_rad", fmt(alpha_spread)}};
    for (auto& c : common_cells(*fdm)) cells.push_back(c);
    add_subtrees(*fdm, {"aero", "forces", "moments"}, cells);
    trim_csv.row(cells);
    if (!ok) {
      std::cerr << name << " " << p.name << ": trim failed\n";
      continue;
    }
    const double alpha = prop(*fdm, "aero/alpha-rad");
    const double theta = prop(*fdm, "attitude/theta-rad");
    const double ptrim = prop(*fdm, "fcs/pitch-trim-cmd-norm");
    const double thr = prop(*fdm, "fcs/throttle-cmd-norm[0]");
    const double de = prop(*fdm, "fcs/elevator-pos-rad");
    const double vt = prop(*fdm, "velocities/vt-fps");

    // Elevator step: the command change that moves the surface by step_deg
    // on the trim side of the (piecewise linear, zero-centred) scaling.
    double slope = (std::fabs(ptrim) > 1e-6) ? de / ptrim : 0.0;
    if (slope <= 0.0) {
      fdm->SetPropertyValue("fcs/pitch-trim-cmd-norm", 0.01);
      fdm->RunIC();
      slope = prop(*fdm, "fcs/elevator-pos-rad") / 0.01;
      trim_once(*fdm, p, nullptr);
    }
    const double dcmd = p.step_deg * kDeg / slope;
    steps_csv.row({{"point", p.name}, {"step_deg_requested", fmt(p.step_deg)},
                   {"elevator_cmd_step_norm", fmt(dcmd)}, {"step_time_s", "1"},
                   {"window_s", fmt(p.window_s)}, {"dt_s", fmt(o.dt)},
                   {"elevator_pos_rad_before", fmt(de)}});

    // Step runs, each from a new trim on the same model; the last is written.
    std::vector<Span> sampled, bare, hold;
    std::vector<StepRow> rows;
    for (int r = 0; r < o.run_reps; ++r) {
      trim_once(*fdm, p, nullptr);
      rows.clear();
      sampled.push_back(step_run(*fdm, p, dcmd, o, &rows));
    }
    write_step(dir / ("step_" + p.name + ".csv"), rows, ne);
    // The same with no sampling (pure JSBSim time).
    for (int r = 0; r < o.run_reps; ++r) {
      trim_once(*fdm, p, nullptr);
      bare.push_back(step_run(*fdm, p, dcmd, o, nullptr));
    }
    // The speed reference of issue 23 section 5: 60 s from the trim, no
    // step, no sampling (the same for every aircraft, the F-16 included).
    Point held = p;
    held.window_s = 60.0;
    for (int r = 0; r < o.run_reps; ++r) {
      trim_once(*fdm, held, nullptr);
      hold.push_back(step_run(*fdm, held, 0.0, o, nullptr));
    }
    timing_row(timing_csv, "run_" + fmt(p.window_s) + "s_step_sampled", p.name, sampled, true);
    timing_row(timing_csv, "run_" + fmt(p.window_s) + "s_step_bare", p.name, bare, true);
    timing_row(timing_csv, "run_60s_hold_bare", p.name, hold, true);
    const double trim_ms = median([&] {
      std::vector<double> v;
      for (auto& sp : cold) v.push_back(sp.cpu * 1e3);
      return v;
    }());
    const double run_ms = median([&] {
      std::vector<double> v;
      for (auto& sp : hold) v.push_back(sp.cpu * 1e3);
      return v;
    }());

    // Point evaluations around this trim (the full set around the first
    // point, a subset around the others).
    struct Pert {
      const char* id;
      double dalpha_deg, dq_degps, dv_frac, dh_ft, delev_cmd, throttle;  // throttle<0: trim
    };
    static const Pert full[] = {
        {"trim", 0, 0, 0, 0, 0, -1},         {"alpha+2", 2, 0, 0, 0, 0, -1},
        {"alpha-2", -2, 0, 0, 0, 0, -1},     {"alpha+5", 5, 0, 0, 0, 0, -1},
        {"q+2", 0, 2, 0, 0, 0, -1},          {"q-3", 0, -3, 0, 0, 0, -1},
        {"V+10%", 0, 0, 0.10, 0, 0, -1},     {"V-10%", 0, 0, -0.10, 0, 0, -1},
        {"h+2000", 0, 0, 0, 2000, 0, -1},    {"elev+0.1", 0, 0, 0, 0, 0.1, -1},
        {"elev-0.15", 0, 0, 0, 0, -0.15, -1}, {"idle", 0, 0, 0, 0, 0, 0.0},
        {"throttle1", 0, 0, 0, 0, 0, 1.0},
        {"combined", 3, 1, -0.05, -1000, -0.1, 0.8},
    };
    static const Pert subset[] = {
        {"trim", 0, 0, 0, 0, 0, -1},     {"alpha+3", 3, 0, 0, 0, 0, -1},
        {"combined", -2, -1, 0.05, 1000, 0.05, 0.3},
    };
    const bool first = (&p == &pts.front());
    const Pert* list = first ? full : subset;
    const size_t n = first ? std::size(full) : std::size(subset);
    for (size_t k = 0; k < n; ++k) {
      const Pert& d = list[k];
      State s{p.h_ft + d.dh_ft, vt * (1.0 + d.dv_frac), alpha + d.dalpha_deg * kDeg,
              theta + d.dalpha_deg * kDeg, d.dq_degps * kDeg, d.delev_cmd, ptrim,
              d.throttle < 0 ? thr : d.throttle, p.fuel_fraction};
      double change = evaluate(*fdm, s);
      auto pc = std::vector<std::pair<std::string, std::string>>{
          {"point", p.name},
          {"perturbation", d.id},
          {"alphadot_last_pass_change", fmt(change)}};
      for (auto& c : common_cells(*fdm)) pc.push_back(c);
      add_subtrees(*fdm, {"aero", "forces", "moments"}, pc);
      point_csv.row(pc);
    }
    std::cerr << name << " " << p.name << ": alpha " << alpha / kDeg << " deg, theta "
              << theta / kDeg << " deg, de " << de / kDeg << " deg, throttle " << thr
              << ", cold trim " << trim_ms << " ms CPU, 60-s run " << run_ms << " ms CPU\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error("missing value for " + a);
      return argv[++i];
    };
    if (a == "--root") o.root = next();
    else if (a == "--points") o.points_file = next();
    else if (a == "--out") o.out = next();
    else if (a == "--aircraft") o.aircraft.push_back(next());
    else if (a == "--write-hz") o.write_hz = std::stod(next());
    else if (a == "--write-hz-late") o.write_hz_late = std::stod(next());
    else if (a == "--early-s") o.early_s = std::stod(next());
    else if (a == "--trim-reps") o.trim_reps = std::stoi(next());
    else if (a == "--run-reps") o.run_reps = std::stoi(next());
    else if (a == "--dt") o.dt = std::stod(next());
    else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  if (o.root.empty() || o.points_file.empty() || o.out.empty()) {
    std::cerr << "usage: jsbsim_reference --root SCRATCH --points points.csv --out DIR "
                 "[--aircraft NAME]... [--write-hz 10] [--early-s 10] [--write-hz-late 1] "
                 "[--trim-reps 21] [--run-reps 3] "
                 "[--dt 1/120]\n";
    return 2;
  }
  try {
    auto pts = read_points(o.points_file);
    std::vector<std::string> names = o.aircraft;
    if (names.empty())
      for (auto& p : pts)
        if (std::find(names.begin(), names.end(), p.aircraft) == names.end())
          names.push_back(p.aircraft);
    for (auto& n : names) {
      std::vector<Point> mine;
      for (auto& p : pts)
        if (p.aircraft == n) mine.push_back(p);
      run_aircraft(o, n, mine);
    }
  } catch (const std::exception& e) {
    std::cerr << "jsbsim_reference: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

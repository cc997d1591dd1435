// SPDX-License-Identifier: Apache-2.0
/// @file
/// The interface every aircraft's aerodynamics and engines sit behind: the
/// generic equations of motion, trim, linearisation and quasi-LPV builders
/// call these and know no aircraft. An implementation (the Hanke 747 build-up,
/// aircraft/hanke747/hanke_aero.h; a compiled expression graph,
/// expr/expression_aero.h) writes its coefficients once as a template on the
/// scalar type; AeroModelFor<Derived> instantiates that template for every
/// scalar the library evaluates (values, the AD types of the Jacobians and the
/// nested tangents of the quasi-LPV form), so values and exact Jacobians come
/// from the same code behind one virtual call (Drake's "default scalars").
///
/// Lift and pitching moment are returned split as
///
///     CL = CL_static + dCL_dalphadot * alphadot + dCL_dnz * n_z
///     Cm = Cm_static + dCm_dalphadot * alphadot + dCm_dnz * n_z
///
/// (alphadot in rad/s, n_z in g), and the equations of motion
/// (model/longitudinal_dynamics.h) solve that loop in closed form; the drag
/// is evaluated after it, with the lift it gave.
///
/// Units: angles in rad and rates in rad/s at this interface. Moments are
/// about the model's reference point (AircraftParams: moment_reference_mac and
/// moment_reference_below_cg_m); the transfer to the cg is done in the
/// equations of motion.
#pragma once

#include <string>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/core/tangent.h"
#include "aerolpv/tables/table.h"

namespace aerolpv {

struct AircraftParams;

/// Where the coefficients are evaluated.
template <class T>
struct AeroCondition {
  T alpha_rad;
  T q_rad_s;
  T speed_m_s;
  T altitude_m;
  T mach;
  T elevator_rad;
  T stabilizer_rad;
  /// The air density at altitude_m (ISA), kg/m^3: the caller has it from
  /// the Mach number's atmosphere, so a model need not evaluate it again.
  T density_kg_m3;
};

/// The coefficients, split as described in the file comment.
template <class T>
struct AeroTerms {
  T cl_static;        ///< CL without the alphadot and n_z terms (includes controls)
  T cl_controls;      ///< the control part of cl_static (excluded from CL_star)
  T dcl_dalphadot;    ///< s/rad: CL per rad/s of alphadot
  T dcl_dnz;          ///< CL per g
  T cm_static;        ///< Cm about the reference point without the alphadot and n_z terms
  T dcm_dalphadot;    ///< s/rad
  T dcm_dnz;          ///< per g
};

/// What the drag may read once the lift loop is solved.
template <class T>
struct DragInputs {
  T cl;               ///< total lift coefficient
  T cl_star;          ///< the lift without the control terms (the paper's eq. 26)
  T alpha_dot_rad_s;
  T load_factor;      ///< n_z, g
};

/// Idle and maximum thrust per engine at a flight condition, N.
struct ThrustLimits {
  double idle_n;
  double max_n;
};

/// The scalar types the library evaluates an aerodynamic model with. Adding a
/// scalar here is all it takes to evaluate every model with it.
#define AEROLPV_AERO_SCALARS(X)                                                                       \
  X(double)                                                                                           \
  X(AutoDiffXd)                                                                                       \
  X(AutoDiffN<3>)                                                                                     \
  X(AutoDiffN<5>)                                                                                     \
  X(AutoDiffN<6>)                                                                                     \
  X(AutoDiffN<8>)                                                                                     \
  X(ad::Tangent<double>)                                                                              \
  X(ad::Tangent<AutoDiffXd>)                                                                          \
  X(ad::Tangent<AutoDiffN<3>>)                                                                        \
  X(ad::Tangent<AutoDiffN<5>>)                                                                        \
  X(ad::Tangent<AutoDiffN<8>>)

/// An aircraft's aerodynamic coefficients (see the file comment). Immutable
/// and shared by every thread; evaluations keep their state on the stack.
class AeroModel {
 public:
  virtual ~AeroModel() = default;

  /// A short description of the model's source ("Hanke CR-114494 tables",
  /// "JSBSim file B747.xml").
  virtual std::string description() const = 0;
  /// True when the aerodynamics come from a data file's expression graph
  /// (the Hanke build-up options of AeroOptions then do not apply).
  virtual bool defined_by_file() const = 0;
  /// Whether the model has the term an AeroOptions switch turns on (the CR-2144
  /// corrections exist only for the Hanke 747): the CLI refuses a switch the
  /// aircraft lacks.
  virtual bool has_cruise_drag_correction() const { return false; }
  virtual bool has_cm_mach_correction() const { return false; }
  virtual bool has_cm_mach_slope_correction() const { return false; }

#define AEROLPV_AERO_MODEL_DECLARE(T)                                                                       \
  virtual AeroTerms<T> terms(const AircraftParams& p, const AeroOptions& opt, const AeroCondition<T>& c,    \
                             LookupCounter* counter) const = 0;                                             \
  virtual T drag(const AircraftParams& p, const AeroOptions& opt, const AeroCondition<T>& c,                \
                 const DragInputs<T>& in, LookupCounter* counter) const = 0;
  AEROLPV_AERO_SCALARS(AEROLPV_AERO_MODEL_DECLARE)
#undef AEROLPV_AERO_MODEL_DECLARE

  /// The static lift coefficient at `c` (its q and controls are zero), and the
  /// drag coefficient there at lift `cl` and load factor `load_factor`: the
  /// first guesses of trim (no derivatives).
  virtual double lift_estimate(const AircraftParams& p, const AeroCondition<double>& c) const = 0;
  virtual double drag_estimate(const AircraftParams& p, const AeroCondition<double>& c, double cl,
                               double load_factor) const = 0;
};

/// Implements every scalar's virtual of AeroModel with `Derived`'s templates
///
///     template <class T> AeroTerms<T> terms_t(const AircraftParams&, const AeroOptions&,
///                                             const AeroCondition<T>&, LookupCounter*) const;
///     template <class T> T drag_t(const AircraftParams&, const AeroOptions&, const AeroCondition<T>&,
///                                 const DragInputs<T>&, LookupCounter*) const;
template <class Derived>
class AeroModelFor : public AeroModel {
 public:
#define AEROLPV_AERO_MODEL_DEFINE(T)                                                                        \
  AeroTerms<T> terms(const AircraftParams& p, const AeroOptions& opt, const AeroCondition<T>& c,            \
                     LookupCounter* counter) const final {                                                  \
    return static_cast<const Derived*>(this)->template terms_t<T>(p, opt, c, counter);                     \
  }                                                                                                         \
  T drag(const AircraftParams& p, const AeroOptions& opt, const AeroCondition<T>& c, const DragInputs<T>& in, \
         LookupCounter* counter) const final {                                                              \
    return static_cast<const Derived*>(this)->template drag_t<T>(p, opt, c, in, counter);                   \
  }
  AEROLPV_AERO_SCALARS(AEROLPV_AERO_MODEL_DEFINE)
#undef AEROLPV_AERO_MODEL_DEFINE
};

/// An aircraft's engines: the thrust per engine is an input, bounded by
/// these limits at the flight condition.
class PropulsionModel {
 public:
  virtual ~PropulsionModel() = default;
  /// Idle and maximum thrust per engine at (mach, altitude_m). Lookups outside
  /// the data are counted in `counter` (if given).
  virtual ThrustLimits limits(const AircraftParams& p, double mach, double altitude_m,
                              LookupCounter* counter) const = 0;
};

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Which aerodynamic model to evaluate: the paper's reduced set (eqs. 23-26)
/// or the complete Hanke build-up, and which CR-2144 corrections to apply.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/options_schema.h"
#include "aerolpv/tables/table.h"

namespace aerolpv {

/// The aerodynamic coefficient set.
enum class AeroModelKind {
  kReduced,   ///< Marcos & Balas eqs. (23)-(26), plus the Cm_alphadot damping of eq. (22)
  kComplete,  ///< Hanke build-up: + aeroelastic increments, load-factor relief,
              ///< CL_alphadot, stabilizer lift and drag (flaps up, gear up)
};

template <>
struct EnumNames<AeroModelKind> {
  static constexpr std::string_view kWhat = "aero model";
  static constexpr std::array<std::pair<AeroModelKind, std::string_view>, 2> kNames{
      {{AeroModelKind::kReduced, "reduced"}, {AeroModelKind::kComplete, "complete"}}};
};

/// Options of the aerodynamic model. Defaults: the paper's reduced model with
/// the Hanke tables as published (see docs/data.md for why).
struct AeroOptions {
  AeroModelKind model = AeroModelKind::kReduced;
  bool cruise_drag_correction = false;  ///< add the CR-2144 Fig. IX-6 drag fit dCD(CL*, M)
  /// Add the CR-2144 Cm_alpha(M) fit dCm(alpha_w, M). Fitted to the flexible
  /// airplane, so it belongs with the complete model; with the reduced model it
  /// makes Cm_alpha worse (docs/data.md, section 3).
  bool cm_mach_correction = false;
  /// Add the CR-2144 Cm_M fit dCm(M, h) (Mach tuck; tools/fit_cm_mach_slope.py,
  /// docs/validation.md "Dynamics"). Fitted to the complete model with both
  /// corrections above and load_factor_terms off.
  bool cm_mach_slope_correction = false;

  /// Build-up terms that can be switched off one at a time, to see what each
  /// contributes (e.g. in `aerolpv derivatives`). All on by default; the first
  /// three and stabilizer_drag only exist in the complete model.
  bool aeroelastic_increments = true;  ///< complete: dCL_ae, dCLalpha_ae, dCm_ae, dCmalpha_ae
  bool load_factor_terms = true;       ///< complete: inertia relief dCL_nz n_z and dCm_nz n_z
  bool alpha_dot_terms = true;         ///< both: Cm_alphadot; complete: CL_alphadot
  bool stabilizer_drag = true;         ///< complete: dCD/dsigma sigma
  bool stabilizer_lift = true;         ///< complete: K_alpha CL_sigma sigma

  /// How every aerodynamic table interpolates. Linear is the data's and the
  /// paper's; the monotone cubic removes the derivative kinks at breakpoints
  /// from Jacobians and LPV models (docs/validation.md, "Smooth interpolation").
  Interpolation interpolation = Interpolation::kLinear;

  /// True when every build-up term is on (the model as published).
  bool all_terms_on() const {
    return aeroelastic_increments && load_factor_terms && alpha_dot_terms && stabilizer_drag &&
           stabilizer_lift;
  }

  /// The CR-2144 configuration of the complete model: the cruise-drag,
  /// Cm(alpha, M) and Cm_M corrections on, the load-factor terms off (the
  /// flexible-airplane data already contain the trimmed inertia relief). The
  /// configuration that meets the dynamics targets best (docs/validation.md,
  /// "Dynamics"); the control study designs on it. Not the default: see
  /// docs/validation.md, "Defaults".
  static AeroOptions cr2144_configuration() {
    AeroOptions o;
    o.model = AeroModelKind::kComplete;
    o.cruise_drag_correction = true;
    o.cm_mach_correction = true;
    o.cm_mach_slope_correction = true;
    o.load_factor_terms = false;
    return o;
  }

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("model", &model).described("aerodynamic model: reduced (paper eqs. 23-26) or complete (Hanke)"));
    a->Visit(field("cruise_drag_correction", &cruise_drag_correction)
                 .described("add the CR-2144 Fig. IX-6 cruise drag fit dCD(CL*, M)"));
    a->Visit(field("cm_mach_correction", &cm_mach_correction)
                 .described("add the CR-2144 Cm_alpha(M) fit dCm(alpha_w, M) (complete model)"));
    a->Visit(field("cm_mach_slope_correction", &cm_mach_slope_correction)
                 .described("add the CR-2144 Cm_M (Mach tuck) fit dCm(M, h)"));
    a->Visit(field("aeroelastic_increments", &aeroelastic_increments)
                 .described("complete model: the aeroelastic increments"));
    a->Visit(field("load_factor_terms", &load_factor_terms)
                 .described("complete model: inertia relief dCL_nz n_z and dCm_nz n_z"));
    a->Visit(field("alpha_dot_terms", &alpha_dot_terms)
                 .described("Cm_alphadot (and CL_alphadot, complete model)"));
    a->Visit(field("stabilizer_drag", &stabilizer_drag).described("complete model: dCD/dsigma sigma"));
    a->Visit(field("stabilizer_lift", &stabilizer_lift).described("complete model: K_alpha CL_sigma sigma"));
    a->Visit(field("interpolation", &interpolation)
                 .described("table interpolation: linear (paper) or monotone-cubic (C1)"));
  }
};

/// "reduced" or "complete".
std::string_view to_string(AeroModelKind kind);
/// Parses "reduced" / "complete". @throws InputError otherwise.
AeroModelKind parse_aero_model_kind(std::string_view text);

}  // namespace aerolpv

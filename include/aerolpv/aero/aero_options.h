/// @file
/// Which aerodynamic model to evaluate: the paper's reduced set (eqs. 23-26)
/// or the complete Hanke build-up, and which CR-2144 corrections to apply.
#pragma once

#include <string>
#include <string_view>

namespace aerolpv {

/// The aerodynamic coefficient set.
enum class AeroModelKind {
  kReduced,   ///< Marcos & Balas eqs. (23)-(26), plus the Cm_alphadot damping of eq. (22)
  kComplete,  ///< Hanke build-up: + aeroelastic increments, load-factor relief,
              ///< CL_alphadot, stabilizer lift and drag (flaps up, gear up)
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

  /// True when every build-up term is on (the model as published).
  bool all_terms_on() const {
    return aeroelastic_increments && load_factor_terms && alpha_dot_terms && stabilizer_drag &&
           stabilizer_lift;
  }
};

/// "reduced" or "complete".
std::string_view to_string(AeroModelKind kind);
/// Parses "reduced" / "complete". @throws InputError otherwise.
AeroModelKind parse_aero_model_kind(std::string_view text);

}  // namespace aerolpv

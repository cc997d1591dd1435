// SPDX-License-Identifier: Apache-2.0
/// @file
/// The nonlinear validation runs of the 747 study (closed_loop.h):
///
/// * `regulation_1`..`_3`: at the paper's point (203 m/s, 7000 m, held by
///   the altitude loop), the paper's Table 1 deflections 1-3 as disturbances
///   at the surfaces and engines, 60 s as in the paper;
/// * `climb`: from 7,000 m and 185 m/s to 10,000 m and 240 m/s: the speed
///   command ramps at 0.1 m/s^2 and the altitude target steps at t = 10 s
///   (the capture loop limits gamma to 1.5 deg, about 1,100 ft/min, and its
///   rate to 0.5 deg/s), 700 s;
/// * `descent`: back from 10,000 m and 240 m/s to 7,000 m and 185 m/s;
/// * `climb_light`, `climb_heavy`, `climb_cg_forward`, `climb_cg_aft`: the
///   climb at 255.8 t (CR-2144's lighter weight) and 320 t, and at cg 0.15
///   and 0.32 MAC, parameters no controller schedules on;
/// * `leave_grid`: at 8,000 m an acceleration to 275 m/s, past the grid's
///   260 m/s, which the scheduled controllers must report.
#pragma once

#include <vector>

#include "b747_lpv_control/closed_loop.h"
#include "marcos_balas_2001/paper_data.h"

namespace aerolpv::studies::b747_control {

std::vector<Scenario> study_scenarios(const PaperData& paper);

/// InputError naming the first unknown name and listing the known ones.
void check_scenario_names(const PaperData& paper, const std::vector<std::string>& names);

}  // namespace aerolpv::studies::b747_control

// SPDX-License-Identifier: Apache-2.0
#pragma once
// The explicit Runge-Kutta tables SUNDIALS 6.4's ARKODE knows by name (arkode_butcher_erk.h),
// the valid values of integrator.arkode.method. Kept apart from ArkodeIntegrator.hpp so that
// reading system/sphDict checks the name without SUNDIALS.

#include <string>
#include <vector>

namespace sluice::integration {

inline const std::vector<std::string>& arkodeMethodNames() {
    static const std::vector<std::string> names{
        "ARKODE_HEUN_EULER_2_1_2",     "ARKODE_BOGACKI_SHAMPINE_4_2_3",
        "ARKODE_ARK324L2SA_ERK_4_2_3", "ARKODE_ZONNEVELD_5_3_4",
        "ARKODE_ARK436L2SA_ERK_6_3_4", "ARKODE_SAYFY_ABURUB_6_3_4",
        "ARKODE_CASH_KARP_6_4_5",      "ARKODE_FEHLBERG_6_4_5",
        "ARKODE_DORMAND_PRINCE_7_4_5", "ARKODE_ARK548L2SA_ERK_8_4_5",
        "ARKODE_VERNER_8_5_6",         "ARKODE_FEHLBERG_13_7_8",
        "ARKODE_KNOTH_WOLKE_3_3",      "ARKODE_ARK437L2SA_ERK_7_3_4",
        "ARKODE_ARK548L2SAb_ERK_8_4_5"};
    return names;
}

} // namespace sluice::integration

#pragma once
/// @file
/// The legacy port's names for the shared 1974 kinematics (core/models/euler_kinematics_1974.h,
/// the one copy): [C] (the listing's CC), [Cp] (CCP), E, Ė·u and the listing's sines.

#include <Eigen/Dense>

#include "core/models/euler_kinematics_1974.h"

namespace drogue::legacy_euler {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

using EulerSines = core::models::EulerSines1974<double>;    ///< SPSI … CPHI
using EulerSinesP = core::models::EulerSinesP1974<double>;  ///< SPSIP … CTHEP
using core::models::CalcC;
using core::models::CalcCp;
using core::models::CalcDCpDpsi;
using core::models::CalcDCpDtheta;
using core::models::CalcE;
using core::models::CalcEdotTimesRates;
using core::models::DeceleratorBodyRates;
using core::models::EulerRatesFromBodyRates;
using core::models::GeneralizedTorques;
using core::models::SinesOf1974;
using core::models::SinesOfP1974;
using core::models::Trig74;

}  // namespace drogue::legacy_euler

#pragma once
/// @file
/// The legacy port's names for the shared 1974 kinematics (core/models/euler_kinematics_1974.h,
/// the one copy): [C] (the listing's CC), [Cp] (CCP), E, Ė·u and the listing's sines.

#include <Eigen/Dense>

#include "core/models/euler_kinematics_1974.h"

namespace drogue::legacy_euler {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

using EulerSines = core::EulerSines1974<double>;    ///< SPSI … CPHI
using EulerSinesP = core::EulerSinesP1974<double>;  ///< SPSIP … CTHEP
using core::CalcC;
using core::CalcCp;
using core::CalcDCpDpsi;
using core::CalcDCpDtheta;
using core::CalcE;
using core::CalcEdotTimesRates;
using core::DeceleratorBodyRates;
using core::EulerRatesFromBodyRates;
using core::GeneralizedTorques;
using core::SinesOf1974;
using core::SinesOfP1974;
using core::Trig74;

}  // namespace drogue::legacy_euler

#pragma once
// The contact map G of the report (eq. 9): contact wrenches -> net wrench at the COM.

#include "poise/math/types.h"

namespace poise::math {

// Transposed adjoint Ad^T for a contact at lever arm r_CP = p_contact - p_com (world frame):
//     [ I    0 ]
//     [ S(r) I ]
// maps a wrench (f; m) acting at the contact point to the same wrench about the COM.
Matrix6d ContactMapBlock(const Eigen::Vector3d& r_ComContact_W);

// Writes the blocks of G = [Ad_1^T ... Ad_m^T] (6 x 6m) into *G for the m lever arms in
// the columns of r_ComContact_W (3 x m). *G must already be 6 x 6m; nothing is allocated.
void FillContactMap(const Eigen::Matrix3Xd& r_ComContact_W, Matrix6Xd* G);

}  // namespace poise::math

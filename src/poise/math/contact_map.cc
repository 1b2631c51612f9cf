#include "poise/math/contact_map.h"

#include "poise/math/rotation.h"

namespace poise::math {

Matrix6d ContactMapBlock(const Eigen::Vector3d& r_ComContact_W) {
  // Ad^T = [I 0; S(r) I]   (report eq. 7 and 9, with the wrench basis B_i = I)
  Matrix6d block = Matrix6d::Identity();
  block.bottomLeftCorner<3, 3>() = Skew(r_ComContact_W);
  return block;
}

void FillContactMap(const Eigen::Matrix3Xd& r_ComContact_W, Matrix6Xd* G) {
  for (Eigen::Index i = 0; i < r_ComContact_W.cols(); ++i) {
    G->middleCols<6>(6 * i) = ContactMapBlock(r_ComContact_W.col(i));
  }
}

}  // namespace poise::math

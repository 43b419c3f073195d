#pragma once

#include "doe/design.hpp"

namespace demcal::doe {

// Variants of the central composite design (Box & Wilson 1951), with
// alpha = (2^d)^(1/4), the axial distance that makes the design rotatable
// (Box & Hunter 1957):
//   circumscribed: corners at +-1, axial points at +-alpha, beyond the cube.
//   inscribed:     the circumscribed design divided by alpha, so the axial
//                  points sit at +-1 and the corners at +-1/alpha; still
//                  rotatable, for factors that cannot leave their range.
//   face_centred:  alpha = 1, axial points on the faces; not rotatable, but
//                  only three levels per factor.
enum class CcdKind { circumscribed, inscribed, face_centred };

// The axial distance in the kind's own coded units: (2^d)^(1/4) for
// circumscribed, 1 for inscribed and face_centred.  It is also the largest
// coded magnitude of the design.
double ccd_alpha(int d, CcdKind kind);

// Coded design: the 2^d corners in standard (Yates) order, then the axial
// pairs (-alpha, +alpha) for factors 1..d, then center_points runs at the
// origin; 2^d + 2d + center_points rows.
// Throws std::invalid_argument unless 1 <= d <= 20 and center_points >= 0.
Eigen::MatrixXd central_composite_coded(int d, int center_points, CcdKind kind);

// The coded design with [-ccd_alpha, ccd_alpha] mapped onto [0, 1], so that
// every run lies inside the parameter ranges it is later scaled to.  In unit
// space the circumscribed and inscribed designs therefore coincide; they
// differ in what a range means (the circumscribed corners sit at
// 0.5 +- 0.5 / alpha, the inscribed axial points on the bounds), which is the
// coded form's business.
Design central_composite(int d, int center_points, CcdKind kind);

}  // namespace demcal::doe

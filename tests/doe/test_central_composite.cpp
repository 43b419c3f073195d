#include "doe/central_composite.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace demcal::doe {
namespace {

constexpr CcdKind kKinds[] = {CcdKind::circumscribed, CcdKind::inscribed,
                              CcdKind::face_centred};

TEST(CentralComposite, PointCountIsCornersPlusAxialPlusCentres) {
  for (CcdKind kind : kKinds) {
    for (int d = 1; d <= 7; ++d) {
      for (int c : {0, 1, 6}) {
        const Design x = central_composite(d, c, kind);
        EXPECT_EQ(x.rows(), (1 << d) + 2 * d + c);
        EXPECT_EQ(x.cols(), d);
        EXPECT_TRUE((x.array() >= 0.0).all() && (x.array() <= 1.0).all());
      }
    }
  }
  EXPECT_EQ(central_composite(3, 6, CcdKind::circumscribed).rows(), 20);  // textbook 3-factor CCD
}

TEST(CentralComposite, RotatableAlpha) {
  EXPECT_NEAR(ccd_alpha(2, CcdKind::circumscribed), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(ccd_alpha(3, CcdKind::circumscribed), 1.681792830507429, 1e-12);
  EXPECT_NEAR(ccd_alpha(4, CcdKind::circumscribed), 2.0, 1e-15);
  EXPECT_EQ(ccd_alpha(4, CcdKind::inscribed), 1.0);
  EXPECT_EQ(ccd_alpha(4, CcdKind::face_centred), 1.0);
}

// Rotatability of a first/second-order design: sum x_i^4 = 3 sum x_i^2 x_j^2
// over the runs (Box & Hunter 1957).
TEST(CentralComposite, CircumscribedAndInscribedAreRotatable) {
  for (CcdKind kind : {CcdKind::circumscribed, CcdKind::inscribed}) {
    for (int d = 2; d <= 6; ++d) {
      const Eigen::MatrixXd x = central_composite_coded(d, 2, kind);
      const double pure = x.col(0).array().pow(4).sum();
      const double mixed = (x.col(0).array().square() * x.col(1).array().square()).sum();
      EXPECT_NEAR(pure, 3.0 * mixed, 1e-9) << "d = " << d;
    }
  }
}

TEST(CentralComposite, CodedLevelsOfEachKind) {
  const double alpha = std::pow(2.0, 0.75);
  const Eigen::MatrixXd ccc = central_composite_coded(3, 1, CcdKind::circumscribed);
  EXPECT_DOUBLE_EQ(ccc.row(0).cwiseAbs().maxCoeff(), 1.0);
  EXPECT_DOUBLE_EQ(ccc(8, 0), -alpha);
  EXPECT_DOUBLE_EQ(ccc(9, 0), alpha);
  EXPECT_TRUE(ccc.row(14).isZero());

  const Eigen::MatrixXd cci = central_composite_coded(3, 1, CcdKind::inscribed);
  EXPECT_NEAR(cci(0, 0), -1.0 / alpha, 1e-15);
  EXPECT_DOUBLE_EQ(cci(9, 0), 1.0);

  const Design ccf = central_composite(3, 1, CcdKind::face_centred);
  for (Eigen::Index i = 0; i < ccf.rows(); ++i) {
    for (Eigen::Index j = 0; j < ccf.cols(); ++j) {
      const double u = ccf(i, j);
      EXPECT_TRUE(u == 0.0 || u == 0.5 || u == 1.0) << u;
    }
  }
}

TEST(CentralComposite, UnitCornersOfCircumscribedSitInsideTheAxialExtent) {
  const Design x = central_composite(2, 0, CcdKind::circumscribed);
  const double alpha = std::sqrt(2.0);
  EXPECT_NEAR(x(0, 0), 0.5 - 0.5 / alpha, 1e-15);
  EXPECT_NEAR(x(3, 1), 0.5 + 0.5 / alpha, 1e-15);
  EXPECT_DOUBLE_EQ(x(4, 0), 0.0);
  EXPECT_DOUBLE_EQ(x(5, 0), 1.0);
  EXPECT_DOUBLE_EQ(x(4, 1), 0.5);
}

TEST(CentralComposite, RejectsInvalidArguments) {
  EXPECT_THROW(central_composite(0, 1, CcdKind::face_centred), std::invalid_argument);
  EXPECT_THROW(central_composite(21, 1, CcdKind::face_centred), std::invalid_argument);
  EXPECT_THROW(central_composite(3, -1, CcdKind::inscribed), std::invalid_argument);
}

}  // namespace
}  // namespace demcal::doe

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "systems/analysis/dormand_prince45_integrator.h"
#include "systems/analysis/runge_kutta4_integrator.h"
#include "systems/analysis/simulator.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// m x'' + c x' + k x = 0, state (x, v).
class MassSpringDamper : public LeafSystem {
 public:
  MassSpringDamper(double m, double c, double k) : LeafSystem("msd"), m_(m), c_(c), k_(k) {
    DeclareContinuousState(Eigen::Vector2d(1.0, 0.0));
    DeclareVectorOutputPort(
        "x", 2,
        [](const Context& context, Eigen::VectorXd* y) { *y = context.get_continuous_state(); },
        DirectFeedthrough::None());
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    const Eigen::VectorXd& x = context.get_continuous_state();
    (*xdot)[0] = x[1];
    (*xdot)[1] = -(c_ * x[1] + k_ * x[0]) / m_;
  }
  double m_, c_, k_;
};

// Underdamped closed form for x(0) = 1, v(0) = 0.
double ClosedForm(double m, double c, double k, double t) {
  const double zeta = c / (2 * std::sqrt(k * m));
  const double wn = std::sqrt(k / m);
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

TEST(IntegratorTest, MassSpringDamperMatchesClosedFormWithRk4) {
  MassSpringDamper msd(2.0, 0.8, 50.0);
  Simulator simulator(msd);
  simulator.set_integrator(std::make_unique<RungeKutta4Integrator>(1e-3));
  for (double t : {0.5, 1.0, 2.0, 5.0}) {
    simulator.AdvanceTo(t);
    EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], ClosedForm(2.0, 0.8, 50.0, t),
                1e-9)
        << "t = " << t;
  }
  EXPECT_EQ(simulator.statistics().integrator_steps, 5000);
}

TEST(IntegratorTest, MassSpringDamperMatchesClosedFormWithDormandPrince) {
  MassSpringDamper msd(2.0, 0.8, 50.0);
  Simulator simulator(msd);
  simulator.set_integrator(std::make_unique<DormandPrince45Integrator>(1e-10, 0.1));
  for (double t : {0.5, 1.0, 2.0, 5.0}) {
    simulator.AdvanceTo(t);
    EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], ClosedForm(2.0, 0.8, 50.0, t),
                1e-8)
        << "t = " << t;
  }
  // Error control takes far fewer steps than the fixed-step method.
  EXPECT_LT(simulator.statistics().integrator_steps, 2000);
}

TEST(IntegratorTest, AccuracySettingControlsTheError) {
  auto error_with = [](double accuracy) {
    MassSpringDamper msd(2.0, 0.8, 50.0);
    Simulator simulator(msd);
    simulator.set_integrator(std::make_unique<DormandPrince45Integrator>(accuracy, 0.1));
    simulator.AdvanceTo(3.0);
    return std::abs(simulator.get_context().get_continuous_state()[0] -
                    ClosedForm(2.0, 0.8, 50.0, 3.0));
  };
  EXPECT_LT(error_with(1e-9), error_with(1e-4));
  EXPECT_LT(error_with(1e-4), 1e-3);
}

TEST(IntegratorTest, BadSettingsAreRejected) {
  EXPECT_THAT([] { RungeKutta4Integrator bad(0.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("step size must be positive")));
  EXPECT_THAT([] { DormandPrince45Integrator bad(2.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("accuracy must be in (0, 1)")));
}

}  // namespace
}  // namespace marlo::systems

// The wrist sensor model's transport delay (sensor.delay_steps, issue 13): reading k is the
// wrench of sample k − d, the first reading repeated until the delay line is full. Its
// `sampling: period-mean` (issue 17): reading k is the mean of the exact wrenches k − m + 1 … k
// over a controller period of m physics steps.
#include "taskframe/sim/wrist_sensor.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

using namespace taskframe;

TEST_CASE("a sensor delayed by d samples reads the wrench of d samples ago") {
  for (int d : {0, 1, 3}) {
    task::SensorSettings settings;
    settings.delay_steps = d;
    sim::WristSensor sensor(settings, 0.001, 1);
    for (int k = 0; k < 10; ++k) {
      const Eigen::Matrix<double, 6, 1> exact = Eigen::Matrix<double, 6, 1>::Constant(k);
      const double expected = std::max(0, k - d);  // sample k − d; sample 0 before it exists
      CHECK(sensor.read(exact)[0] == expected);
    }
  }
}

TEST_CASE("a period-mean sensor reads the mean of the wrench over the controller's period") {
  // A ramp x_k = k² (not linear, so the mean differs from the middle sample): the mean of
  // (k − 3)² … k² over a 4 ms period of 1 ms steps, of 0² … k² until four samples exist.
  task::SensorSettings settings;
  settings.sampling = task::SensorSettings::Sampling::kPeriodMean;
  sim::WristSensor averaging(settings, 0.001, 4);
  settings.sampling = task::SensorSettings::Sampling::kInstant;
  sim::WristSensor instant(settings, 0.001, 4);
  for (int k = 0; k < 12; ++k) {
    const Eigen::Matrix<double, 6, 1> exact = Eigen::Matrix<double, 6, 1>::Constant(k * k);
    double sum = 0;
    const int first = std::max(0, k - 3);
    for (int j = first; j <= k; ++j) sum += j * j;
    CHECK(averaging.read(exact)[2] == Approx(sum / (k - first + 1)).epsilon(1e-15));
    CHECK(instant.read(exact)[2] == k * k);
  }
}

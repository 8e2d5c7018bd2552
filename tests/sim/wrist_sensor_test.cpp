// The wrist sensor model's transport delay (sensor.delay_steps, issue 13): reading k is the
// wrench of sample k − d, the first reading repeated until the delay line is full.
#include "taskframe/sim/wrist_sensor.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

using namespace taskframe;

TEST_CASE("a sensor delayed by d samples reads the wrench of d samples ago") {
  for (int d : {0, 1, 3}) {
    task::SensorSettings settings;
    settings.delay_steps = d;
    sim::WristSensor sensor(settings, 0.001);
    for (int k = 0; k < 10; ++k) {
      const Eigen::Matrix<double, 6, 1> exact = Eigen::Matrix<double, 6, 1>::Constant(k);
      const double expected = std::max(0, k - d);  // sample k − d; sample 0 before it exists
      CHECK(sensor.read(exact)[0] == expected);
    }
  }
}

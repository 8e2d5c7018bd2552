#pragma once
// The joint states every dynamics benchmark runs on: 64 random (q, q̇, q̈) from a fixed seed,
// as Eigen vectors and as KDL joint arrays (the same numbers for both libraries).
#include <Eigen/Core>
#include <cmath>
#include <kdl/jntarray.hpp>
#include <random>
#include <vector>

namespace bench {

struct States {
  std::vector<Eigen::VectorXd> q, qd, qdd;
  std::vector<KDL::JntArray> q_kdl, qd_kdl, qdd_kdl;
  explicit States(int n) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 64; ++k) {
      Eigen::VectorXd a(n), b(n), c(n);
      for (int i = 0; i < n; ++i) {
        a[i] = M_PI * u(rng);
        b[i] = 2 * u(rng);
        c[i] = 5 * u(rng);
      }
      q.push_back(a);
      qd.push_back(b);
      qdd.push_back(c);
      KDL::JntArray ka(n), kb(n), kc(n);
      ka.data = a;
      kb.data = b;
      kc.data = c;
      q_kdl.push_back(ka);
      qd_kdl.push_back(kb);
      qdd_kdl.push_back(kc);
    }
  }
};

}  // namespace bench

#pragma once
// The joint states every dynamics benchmark runs on: 64 random (q, q̇, q̈) from a fixed seed,
// as Eigen vectors and as KDL joint arrays (the same numbers for both libraries).
#include <Eigen/Core>
#include <cmath>
#include <kdl/jntarray.hpp>
#include <random>
#include <vector>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/rnea.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/robot_model.hpp"
#include "taskframe/model/workspace.hpp"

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

// --- taskframe: M(q) by CRBA, inverse dynamics by RNEA, the tool Jacobian
inline void taskframeCrba(benchmark::State& state, const taskframe::model::RobotModel& robot,
                          const States& x) {
  taskframe::model::Workspace ws(robot);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(taskframe::dynamics::crba(robot, ws, x.q[k++ & 63]).data());
    benchmark::ClobberMemory();
  }
}
inline void taskframeRnea(benchmark::State& state, const taskframe::model::RobotModel& robot,
                          const States& x) {
  taskframe::model::Workspace ws(robot);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 63;
    benchmark::DoNotOptimize(
        taskframe::dynamics::rnea(robot, ws, x.q[i], x.qd[i], x.qdd[i]).data());
    benchmark::ClobberMemory();
  }
}
inline void taskframeToolJacobian(benchmark::State& state,
                                  const taskframe::model::RobotModel& robot, const States& x) {
  taskframe::model::Workspace ws(robot);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(taskframe::kinematics::toolJacobian(robot, ws, x.q[k++ & 63]).data());
    benchmark::ClobberMemory();
  }
}

// --- KDL on the same chain: ChainDynParam, ChainIdSolver_RNE, ChainJntToJacSolver
inline void kdlJntToMass(benchmark::State& state, const KDL::Chain& chain, const KDL::Vector& g,
                         const States& x) {
  KDL::ChainDynParam solver(chain, g);
  KDL::JntSpaceInertiaMatrix M(chain.getNrOfJoints());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.JntToMass(x.q_kdl[k++ & 63], M));
    benchmark::DoNotOptimize(M.data.data());
    benchmark::ClobberMemory();
  }
}
inline void kdlCartToJnt(benchmark::State& state, const KDL::Chain& chain, const KDL::Vector& g,
                         const States& x) {
  KDL::ChainIdSolver_RNE solver(chain, g);
  KDL::JntArray tau(chain.getNrOfJoints());
  const KDL::Wrenches wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 63;
    benchmark::DoNotOptimize(
        solver.CartToJnt(x.q_kdl[i], x.qd_kdl[i], x.qdd_kdl[i], wrenches, tau));
    benchmark::DoNotOptimize(tau.data.data());
    benchmark::ClobberMemory();
  }
}
inline void kdlJntToJac(benchmark::State& state, const KDL::Chain& chain, const States& x) {
  KDL::ChainJntToJacSolver solver(chain);
  KDL::Jacobian J(chain.getNrOfJoints());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.JntToJac(x.q_kdl[k++ & 63], J));
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace bench

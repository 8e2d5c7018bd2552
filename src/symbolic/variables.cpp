#include "taskframe/symbolic/variables.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "exact.hpp"

namespace taskframe::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

JointVariables jointVariables(const model::RobotModel& model) {
  const int n = model.dof();
  JointVariables vars;
  vars.theta_from_q.resize(n, n);
  for (int j = 0; j < n; ++j) {
    const std::string k = std::to_string(j + 1);
    vars.q.emplace_back(joined({"q", k}), joined({"q_{", k, "}"}));
    vars.qd.emplace_back(joined({"dq", k}), joined({"\\dot{q}_{", k, "}"}));
    vars.qdd.emplace_back(joined({"ddq", k}), joined({"\\ddot{q}_{", k, "}"}));
    vars.z.emplace_back(joined({"z", k}));
    vars.revolute.push_back(model.bodies[j].type == model::JointType::kRevolute);
    for (int i = 0; i < n; ++i) {
      const double a = model.theta_from_q(i, j);
      if (a != std::round(a)) {
        throw std::invalid_argument("symbolic dynamics need an integer map theta = A q");
      }
      vars.theta_from_q(i, j) = static_cast<int>(a);
    }
  }
  return vars;
}

namespace {

/// w = e^{iθ_i} = Π_j z_j^{A_ij}.
ex expTheta(const JointVariables& vars, int i) {
  ex w = 1;
  for (int j = 0; j < static_cast<int>(vars.q.size()); ++j) {
    const int a = vars.theta_from_q(i, j);
    if (a == 0) continue;
    if (!vars.revolute[j]) {
      throw std::invalid_argument("a revolute angle depends on a prismatic coordinate");
    }
    w *= GiNaC::pow(vars.z[j], a);
  }
  return w;
}

}  // namespace

ex cosTheta(const JointVariables& vars, int i) {
  const ex w = expTheta(vars, i);
  return (w + 1 / w) / 2;
}

ex sinTheta(const JointVariables& vars, int i) {
  const ex w = expTheta(vars, i);
  return -GiNaC::I * (w - 1 / w) / 2;
}

ex prismaticTheta(const JointVariables& vars, int i) {
  ex theta = 0;
  for (int j = 0; j < static_cast<int>(vars.q.size()); ++j) {
    theta += vars.theta_from_q(i, j) * vars.q[j];
  }
  return theta;
}

ex diffQ(const JointVariables& vars, const ex& e, int j) {
  if (vars.revolute[j]) return (GiNaC::I * vars.z[j] * e.diff(vars.z[j])).expand();
  return e.diff(vars.q[j]).expand();
}

namespace {

/// One term of an expanded Laurent form, split into its z exponents and the rest.
void splitTerm(const JointVariables& vars, const ex& term, std::vector<int>& alpha, ex& rest) {
  const int n = static_cast<int>(vars.z.size());
  alpha.assign(n, 0);
  rest = 1;
  auto factor = [&](const ex& f) {
    for (int j = 0; j < n; ++j) {
      if (f.is_equal(vars.z[j])) {
        alpha[j] += 1;
        return;
      }
      if (GiNaC::is_a<GiNaC::power>(f) && f.op(0).is_equal(vars.z[j])) {
        alpha[j] += GiNaC::ex_to<numeric>(f.op(1)).to_int();
        return;
      }
    }
    rest *= f;
  };
  if (GiNaC::is_a<GiNaC::mul>(term)) {
    for (const ex& f : term) factor(f);
  } else {
    factor(term);
  }
}

/// An expanded expression is real when every number in it is.
bool isReal(const ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (GiNaC::is_a<numeric>(*it) && !GiNaC::ex_to<numeric>(*it).is_real()) return false;
  }
  return true;
}

/// factor(e) with every factor expanded: GiNaC's factor may leave a factor partly collected,
/// differently from run to run.
ex factored(const ex& e) {
  const auto expanded_factor = [](const ex& f) {
    return GiNaC::is_a<GiNaC::power>(f) ? GiNaC::pow(f.op(0).expand(), f.op(1)) : f.expand();
  };
  const ex f = GiNaC::factor(e);
  if (!GiNaC::is_a<GiNaC::mul>(f)) return expanded_factor(f);
  ex out = 1;
  for (const ex& factor : f) out *= expanded_factor(factor);
  return out;
}

}  // namespace

ex toTrig(const JointVariables& vars, const ex& e) {
  // P z^α + N z^-α = (P + N) cos(α·q) + i (P − N) sin(α·q).
  const int n = static_cast<int>(vars.z.size());
  std::map<std::vector<int>, std::pair<ex, ex>> by_frequency;  // α → (P, N)
  const ex expanded = e.expand();
  const auto add_term = [&](const ex& term) {
    std::vector<int> alpha;
    ex rest;
    splitTerm(vars, term, alpha, rest);
    int last = n - 1;
    while (last >= 0 && alpha[last] == 0) --last;
    if (last >= 0 && alpha[last] < 0) {
      for (int& a : alpha) a = -a;
      by_frequency[alpha].second += rest;
    } else {
      by_frequency[alpha].first += rest;
    }
  };
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (const ex& term : expanded) add_term(term);
  } else if (!expanded.is_zero()) {
    add_term(expanded);
  }
  ex result = 0;
  for (const auto& [alpha, pn] : by_frequency) {
    ex angle = 0;
    for (int j = 0; j < n; ++j) angle += alpha[j] * vars.q[j];
    if (angle.is_zero()) {  // the constant term: P alone
      if (!isReal(pn.first)) throw std::logic_error("toTrig: the expression is not real");
      result += factored(pn.first);
      continue;
    }
    const ex a = (pn.first + pn.second).expand();
    const ex b = (GiNaC::I * (pn.first - pn.second)).expand();
    if (!isReal(a) || !isReal(b)) throw std::logic_error("toTrig: the expression is not real");
    if (!a.is_zero()) result += factored(a) * GiNaC::cos(angle);
    if (!b.is_zero()) result += factored(b) * GiNaC::sin(angle);
  }
  return result;
}

namespace {

/// The simplest fraction in [lo, hi], 0 < lo ≤ hi (continued fractions; Stern–Brocot).
numeric simplestBetween(const numeric& lo, const numeric& hi) {
  const numeric floor_lo = GiNaC::iquo(lo.numer(), lo.denom());
  if (floor_lo == lo) return floor_lo;
  if (floor_lo + 1 <= hi) return floor_lo + 1;
  return floor_lo + 1 / simplestBetween(1 / (hi - floor_lo), 1 / (lo - floor_lo));
}

}  // namespace

numeric exactNumber(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("exactNumber: not a finite number");
  int exponent = 0;
  const double mantissa = std::frexp(std::fabs(x), &exponent);  // |x| = mantissa · 2^exponent
  const long digits = static_cast<long>(std::ldexp(mantissa, 53));
  const numeric exact =
      numeric(digits) * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(2), exponent - 53));
  const numeric relative(1, 100000000000000L);
  const numeric tolerance = exact > 1 ? numeric(relative * exact) : relative;
  if (exact <= tolerance) return 0;
  const numeric simplest = simplestBetween(exact - tolerance, exact + tolerance);
  return x < 0 ? numeric(-simplest) : simplest;
}

double evaluate(const ex& e, const GiNaC::exmap& values) {
  const ex value = e.subs(values).evalf();
  if (!GiNaC::is_a<numeric>(value)) {
    throw std::invalid_argument("evaluate: symbols left in the expression");
  }
  return GiNaC::ex_to<numeric>(value).real().to_double();
}

GiNaC::exmap stateValues(const JointVariables& vars, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  GiNaC::exmap values;
  for (int j = 0; j < q.size(); ++j) values[vars.q[j]] = q[j];
  for (int j = 0; j < qd.size(); ++j) values[vars.qd[j]] = qd[j];
  for (int j = 0; j < qdd.size(); ++j) values[vars.qdd[j]] = qdd[j];
  return values;
}

}  // namespace taskframe::symbolic

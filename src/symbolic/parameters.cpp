#include "taskframe/symbolic/parameters.hpp"

#include <string>

#include "exact.hpp"
#include "taskframe/symbolic/variables.hpp"

namespace taskframe::symbolic {

using GiNaC::ex;

namespace {

const char* const kAxis[3] = {"x", "y", "z"};

/// Link k's centre of mass in its link frame: numbers that are zero stay zero, the others become
/// symbols (added to `params`).
GiNaC::matrix comSymbols(int k, const Eigen::Vector3d& com_link, Parameters& params) {
  GiNaC::matrix c(3, 1);
  int nonzero = 0;
  for (int a = 0; a < 3; ++a) nonzero += exactNumber(com_link[a]).is_zero() ? 0 : 1;
  const std::string index = std::to_string(k);
  for (int a = 0; a < 3; ++a) {
    const GiNaC::numeric value = exactNumber(com_link[a]);
    if (value.is_zero()) continue;
    const std::string_view axis = nonzero == 1 ? "" : kAxis[a];
    const GiNaC::realsymbol s(joined({"dc", index, axis}),
                              joined({"d_{c", index, nonzero == 1 ? "" : ",", axis, "}"}));
    params.symbols.push_back(s);
    params.values[s] = value;
    c(a, 0) = s;
  }
  return c;
}

/// Link k's inertia about its centre of mass in the link frame, symbols for the non-zero entries.
GiNaC::matrix inertiaSymbols(int k, const Eigen::Matrix3d& inertia_link, Parameters& params) {
  GiNaC::matrix I(3, 3);
  const std::string index = std::to_string(k);
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      const GiNaC::numeric value = exactNumber(inertia_link(a, b));
      if (value.is_zero()) continue;
      const std::string axes = std::string(kAxis[a]) + kAxis[b];
      const GiNaC::realsymbol s(joined({"I", index, axes}), joined({"I_{", index, ",", axes, "}"}));
      params.symbols.push_back(s);
      params.values[s] = value;
      I(a, b) = s;
      I(b, a) = s;
    }
  }
  return I;
}

/// m, m c and I_c + m (cᵀc 1 − c cᵀ) (parallel-axis theorem) for a centre of mass c and an
/// inertia I_c about it, both in the joint frame.
LinkInertials aboutJointOrigin(const ex& mass, const GiNaC::matrix& c, const GiNaC::matrix& I_c) {
  LinkInertials link{mass, GiNaC::matrix(3, 1), GiNaC::matrix(3, 3)};
  const ex cc = (c(0, 0) * c(0, 0) + c(1, 0) * c(1, 0) + c(2, 0) * c(2, 0));
  for (int a = 0; a < 3; ++a) {
    link.first_moment(a, 0) = (mass * c(a, 0)).expand();
    for (int b = 0; b < 3; ++b) {
      link.inertia(a, b) =
          (I_c(a, b) + mass * ((a == b ? cc : ex(0)) - c(a, 0) * c(b, 0))).expand();
    }
  }
  return link;
}

}  // namespace

Parameters physicalParameters(const model::RobotModel& model) {
  Parameters params;
  for (int i = 0; i < model.dof(); ++i) {
    const model::Body& body = model.bodies[i];
    const int k = i + 1;
    // The file wrote the inertials in the link frame; the model keeps them in the joint frame.
    const Eigen::Matrix3d R_joint_link = body.T_joint_link.linear();
    const Eigen::Vector3d com_link = body.T_joint_link.inverse() * body.inertial.com;
    const Eigen::Matrix3d inertia_link =
        R_joint_link.transpose() * body.inertial.inertia * R_joint_link;

    ex mass = 0;
    const GiNaC::numeric mass_value = exactNumber(body.inertial.mass);
    if (!mass_value.is_zero()) {
      const std::string index = std::to_string(k);
      const GiNaC::realsymbol m(joined({"m", index}), joined({"m_{", index, "}"}));
      params.symbols.push_back(m);
      params.values[m] = mass_value;
      mass = m;
    }
    const GiNaC::matrix c_link = comSymbols(k, com_link, params);
    const GiNaC::matrix I_link = inertiaSymbols(k, inertia_link, params);
    const GiNaC::matrix R = exactMatrix(R_joint_link);
    const GiNaC::matrix c_joint = R.mul(c_link).add(exactVector(body.T_joint_link.translation()));
    const GiNaC::matrix I_joint = R.mul(I_link).mul(R.transpose());
    params.links.push_back(aboutJointOrigin(mass, c_joint, I_joint));
  }
  return params;
}

Parameters fileParameters(const model::RobotModel& model) {
  const Parameters physical = physicalParameters(model);
  Parameters numbers;
  for (const LinkInertials& link : physical.links) {
    numbers.links.push_back({link.mass.subs(physical.values),
                             GiNaC::ex_to<GiNaC::matrix>(link.first_moment.subs(physical.values)),
                             GiNaC::ex_to<GiNaC::matrix>(link.inertia.subs(physical.values))});
  }
  return numbers;
}

Parameters standardParameters(const Parameters& physical) {
  static const char* const kFirstMoment[3] = {"MX", "MY", "MZ"};
  static const char* const kInertia[3][3] = {
      {"XX", "XY", "XZ"}, {"XY", "YY", "YZ"}, {"XZ", "YZ", "ZZ"}};
  Parameters standard;
  for (std::size_t i = 0; i < physical.links.size(); ++i) {
    const LinkInertials& link = physical.links[i];
    const std::string k = std::to_string(i + 1);
    LinkInertials out{link.mass, GiNaC::matrix(3, 1), GiNaC::matrix(3, 3)};
    if (GiNaC::is_a<GiNaC::symbol>(link.mass)) {
      standard.symbols.push_back(GiNaC::ex_to<GiNaC::realsymbol>(link.mass));
      standard.values[link.mass] = link.mass;
    }
    auto symbolFor = [&](const ex& meaning, const std::string& name) -> ex {
      if (meaning.is_zero()) return 0;
      const GiNaC::realsymbol s(joined({name, k}), joined({name, "_{", k, "}"}));
      standard.symbols.push_back(s);
      standard.values[s] = meaning;
      return s;
    };
    for (int a = 0; a < 3; ++a)
      out.first_moment(a, 0) = symbolFor(link.first_moment(a, 0), kFirstMoment[a]);
    for (int a = 0; a < 3; ++a) {
      for (int b = a; b < 3; ++b) {
        out.inertia(a, b) = symbolFor(link.inertia(a, b), kInertia[a][b]);
        out.inertia(b, a) = out.inertia(a, b);
      }
    }
    standard.links.push_back(out);
  }
  return standard;
}

}  // namespace taskframe::symbolic

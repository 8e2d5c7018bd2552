// `taskframe dynamics ROBOT --symbolic [--json | --latex] [--parameters symbolic]`: M(q),
// c(q, q̇), g(q) in closed form, and the regressor τ = Y a (docs/dynamics.md, "Closed forms").
#include <iostream>

#include "commands.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/symbolic/dynamics.hpp"
#include "taskframe/symbolic/print.hpp"
#include "taskframe/symbolic/regressor.hpp"

namespace taskframe::app {
namespace {

using GiNaC::ex;

std::string infix(const ex& e) { return symbolic::infixText(e); }

std::string latex(const ex& e) { return symbolic::latexText(e); }

template <class Symbols>
std::string nameList(const Symbols& symbols) {
  std::string out;
  for (const auto& s : symbols) out += (out.empty() ? "" : ", ") + infix(s);
  return out;
}

Json names(const std::vector<GiNaC::realsymbol>& symbols) {
  Json out = Json::Array{};
  for (const auto& s : symbols) out.push(infix(s));
  return out;
}

Json entries(const GiNaC::matrix& m, bool as_rows) {
  Json out = Json::Array{};
  for (unsigned r = 0; r < m.rows(); ++r) {
    if (!as_rows) {
      out.push(infix(m(r, 0)));
      continue;
    }
    Json row = Json::Array{};
    for (unsigned c = 0; c < m.cols(); ++c) row.push(infix(m(r, c)));
    out.push(std::move(row));
  }
  return out;
}

std::string latexMatrix(const GiNaC::matrix& m) {
  std::string out = "\\begin{pmatrix}";
  for (unsigned r = 0; r < m.rows(); ++r) {
    out += r == 0 ? "\n  " : " \\\\\n  ";
    for (unsigned c = 0; c < m.cols(); ++c) out += (c == 0 ? "" : " & ") + latex(m(r, c));
  }
  return out + "\n\\end{pmatrix}";
}

/// One entry per line, `name = value`; `upper` prints a symmetric matrix's entries i ≤ j only.
void printEntries(const std::string& name, const GiNaC::matrix& m, bool upper) {
  for (unsigned r = 0; r < m.rows(); ++r) {
    for (unsigned c = upper ? r : 0; c < m.cols(); ++c) {
      std::cout << "  " << name << r + 1 << (m.cols() > 1 ? std::to_string(c + 1) : "") << " = "
                << infix(m(r, c)) << "\n";
    }
  }
}

struct ClosedForms {
  symbolic::JointVariables vars;
  symbolic::Parameters parameters;
  symbolic::SymbolicDynamics dynamics;
  symbolic::LinearParametrization linear;  ///< with symbolic parameters only
};

void printJson(const model::RobotModel& robot, const ClosedForms& f, bool symbolic_parameters) {
  Json out = Json::object();
  out["robot"] = robot.name;
  out["coordinates"] = robot.usesJointCoordinates() ? "joint" : "absolute";
  Json variables = Json::object();
  variables["q"] = names(f.vars.q);
  variables["qd"] = names(f.vars.qd);
  if (symbolic_parameters) variables["qdd"] = names(f.vars.qdd);
  out["variables"] = std::move(variables);
  out["M"] = entries(f.dynamics.M, true);
  out["c"] = entries(f.dynamics.c, false);
  out["g"] = entries(f.dynamics.g, false);
  if (symbolic_parameters) {
    Json parameters = Json::object();
    for (const auto& s : f.parameters.symbols) {
      parameters[infix(s)] = symbolic::evaluate(s, f.parameters.values);
    }
    out["parameters"] = std::move(parameters);
    Json coefficients = Json::object();
    for (std::size_t r = 0; r < f.linear.names.size(); ++r) {
      coefficients[infix(f.linear.names[r])] = infix(f.linear.coefficients[r]);
    }
    out["coefficients"] = std::move(coefficients);
    out["Y"] = entries(f.linear.Y, true);
  }
  std::cout << out.dump() << "\n";
}

void printLatex(const model::RobotModel& robot, const ClosedForms& f, bool symbolic_parameters) {
  std::cout << "% " << robot.name << ": closed forms (taskframe dynamics --symbolic --latex)\n"
            << "\\begin{align*}\n"
            << "M(q) &= " << latexMatrix(f.dynamics.M) << " \\\\\n"
            << "c(q, \\dot{q}) &= " << latexMatrix(f.dynamics.c) << " \\\\\n"
            << "g(q) &= " << latexMatrix(f.dynamics.g);
  if (symbolic_parameters) {
    for (std::size_t r = 0; r < f.linear.names.size(); ++r) {
      std::cout << " \\\\\n"
                << latex(f.linear.names[r]) << " &= " << latex(f.linear.coefficients[r]);
    }
    std::cout << " \\\\\nY(q, \\dot{q}, \\ddot{q}) &= " << latexMatrix(f.linear.Y);
  }
  std::cout << "\n\\end{align*}\n";
}

void printText(const model::RobotModel& robot, const ClosedForms& f, bool symbolic_parameters) {
  std::cout << "robot " << robot.name << " (" << robot.dof() << " dof, "
            << (robot.usesJointCoordinates() ? "joint" : "absolute")
            << " coordinates), closed forms"
            << (symbolic_parameters ? " in symbolic parameters" : " with the file's parameters")
            << "\nq = (" << nameList(f.vars.q) << "), qd = (" << nameList(f.vars.qd) << ")\n";
  if (symbolic_parameters) {
    std::cout << "parameters (the file's values):";
    for (const auto& s : f.parameters.symbols)
      std::cout << " " << s << " = " << f.parameters.values.at(s);
    std::cout << "\n";
  }
  std::cout << "M(q) (symmetric, entries i <= j):\n";
  printEntries("M", f.dynamics.M, true);
  std::cout << "c(q, qd):\n";
  printEntries("c", f.dynamics.c, false);
  std::cout << "g(q):\n";
  printEntries("g", f.dynamics.g, false);
  if (symbolic_parameters) {
    std::cout << "dynamic coefficients (" << f.linear.names.size()
              << ", a minimal set; tau = Y(q, qd, qdd) a):\n";
    for (std::size_t r = 0; r < f.linear.names.size(); ++r) {
      std::cout << "  " << f.linear.names[r] << " = " << infix(f.linear.coefficients[r]) << "\n";
    }
    std::cout << "regressor Y(q, qd, qdd), qdd = (" << nameList(f.vars.qdd) << "):\n";
    printEntries("Y", f.linear.Y, false);
  }
}

}  // namespace

int symbolicDynamicsCommand(const std::filesystem::path& robot_file, const model::UrdfChain& chain,
                            SymbolicFormat format, bool symbolic_parameters) {
  const model::RobotModel robot = readRobotArgument(robot_file, chain);
  ClosedForms f;
  f.vars = symbolic::jointVariables(robot);
  f.parameters =
      symbolic_parameters ? symbolic::physicalParameters(robot) : symbolic::fileParameters(robot);
  f.dynamics = symbolic::symbolicDynamics(robot, f.vars, f.parameters);
  if (symbolic_parameters) {
    f.linear = symbolic::linearParametrization(robot, f.vars, f.parameters);
  }
  switch (format) {
    case SymbolicFormat::kJson:
      printJson(robot, f, symbolic_parameters);
      break;
    case SymbolicFormat::kLatex:
      printLatex(robot, f, symbolic_parameters);
      break;
    case SymbolicFormat::kText:
      printText(robot, f, symbolic_parameters);
      break;
  }
  return kExitOk;
}

}  // namespace taskframe::app

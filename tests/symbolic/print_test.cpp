// symbolic::infixText and latexText: the syntax of include/taskframe/symbolic/print.hpp. (That the
// text does not depend on GiNaC's term order is checked across runs, tests/cli/.)
#include "taskframe/symbolic/print.hpp"

#include <catch2/catch.hpp>

namespace {

using GiNaC::ex;

}  // namespace

TEST_CASE("closed forms print in infix and LaTeX syntax", "[symbolic]") {
  const GiNaC::realsymbol q2("q2", "q_{2}"), q3("q3", "q_{3}"), m3("m3", "m_{3}"),
      m4("m4", "m_{4}"), dc3("dc3", "d_{c3}"), dq2("dq2", "\\dot{q}_{2}");
  using taskframe::symbolic::infixText;
  using taskframe::symbolic::latexText;
  // Positive terms first, then by text: the exam's cos(q3 − q2).
  CHECK(infixText(cos(q3 - q2)) == "cos(q3 - q2)");
  CHECK(infixText(cos(-q3 + q2)) == "cos(q2 - q3)");
  // A sum inside a product gets a positive leading term, the sign goes out front.
  CHECK(infixText((-m3 - m4) * sin(q2)) == "-(m3 + m4)*sin(q2)");
  CHECK(infixText((m4 - dc3 * m3) * cos(q3)) == "-(dc3*m3 - m4)*cos(q3)");
  CHECK(infixText((dc3 * m3 - m4) * cos(q3)) == "(dc3*m3 - m4)*cos(q3)");
  // Numbers exact, powers with ^, factors: numbers, sums, symbols and powers, functions.
  CHECK(infixText(GiNaC::numeric(-5, 8) * sin(q2) * dq2 * (2 * q3 + dq2)) ==
        "-5/8*(dq2 + 2*q3)*dq2*sin(q2)");
  CHECK(infixText(GiNaC::numeric(981, 100) * pow(dq2, 2) * m3) == "981/100*dq2^2*m3");
  CHECK(latexText(GiNaC::numeric(5, 4) * cos(q2) + GiNaC::numeric(25, 12)) ==
        "\\frac{25}{12} + \\frac{5}{4} \\cos(q_{2})");
  CHECK(latexText(pow(dq2, 2) * (m3 + m4)) == "\\left(m_{3} + m_{4}\\right) \\dot{q}_{2}^{2}");
}

#include "taskframe/symbolic/regressor.hpp"

#include <map>
#include <stdexcept>
#include <string>

#include "exact.hpp"
#include "taskframe/symbolic/dynamics.hpp"

namespace taskframe::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

/// A term c · rest of an expanded expression, split into its number c and the rest.
std::pair<numeric, ex> splitNumber(const ex& term) {
  if (GiNaC::is_a<numeric>(term)) return {GiNaC::ex_to<numeric>(term), 1};
  if (!GiNaC::is_a<GiNaC::mul>(term)) return {1, term};
  numeric c = 1;
  ex rest = 1;
  for (const ex& f : term) {
    if (GiNaC::is_a<numeric>(f)) {
      c *= GiNaC::ex_to<numeric>(f);
    } else {
      rest *= f;
    }
  }
  return {c, rest};
}

struct RowKey {
  int joint;
  ex monomial;
};

struct RowKeyLess {
  bool operator()(const RowKey& a, const RowKey& b) const {
    if (a.joint != b.joint) return a.joint < b.joint;
    return GiNaC::ex_is_less()(a.monomial, b.monomial);
  }
};

/// The coefficients of the columns of Y_π on the monomials of the exponential form: one row per
/// (joint, monomial), one column per standard parameter.
std::vector<std::vector<numeric>> coefficientMatrix(const std::vector<GiNaC::matrix>& columns) {
  std::map<RowKey, std::vector<numeric>, RowKeyLess> rows;
  const std::size_t k = columns.size();
  for (std::size_t p = 0; p < k; ++p) {
    for (unsigned i = 0; i < columns[p].rows(); ++i) {
      const ex e = columns[p](i, 0);
      auto add_term = [&](const ex& term) {
        const auto [c, rest] = splitNumber(term);
        auto [row, inserted] = rows.try_emplace(RowKey{static_cast<int>(i), rest});
        if (inserted) row->second.assign(k, numeric(0));
        row->second[p] += c;
      };
      if (GiNaC::is_a<GiNaC::add>(e)) {
        for (const ex& term : e) add_term(term);
      } else if (!e.is_zero()) {
        add_term(e);
      }
    }
  }
  std::vector<std::vector<numeric>> out;
  for (auto& [key, row] : rows) out.push_back(std::move(row));
  return out;
}

/// Reduced row echelon form in place; returns the pivot columns, left to right.
std::vector<int> reduceRows(std::vector<std::vector<numeric>>& a, std::size_t cols) {
  std::vector<int> pivots;
  std::size_t r = 0;
  for (std::size_t c = 0; c < cols && r < a.size(); ++c) {
    std::size_t best = r;
    while (best < a.size() && a[best][c].is_zero()) ++best;
    if (best == a.size()) continue;
    std::swap(a[r], a[best]);
    const numeric lead = a[r][c];
    for (numeric& x : a[r]) x /= lead;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (i == r || a[i][c].is_zero()) continue;
      const numeric f = a[i][c];
      for (std::size_t j = c; j < cols; ++j) a[i][j] -= f * a[r][j];
    }
    pivots.push_back(static_cast<int>(c));
    ++r;
  }
  return pivots;
}

}  // namespace

LinearParametrization linearParametrization(const model::RobotModel& model,
                                            const JointVariables& vars,
                                            const Parameters& physical) {
  const Parameters standard = standardParameters(physical);
  const GiNaC::matrix M = inertiaMatrixLaurent(model, vars, standard);
  const GiNaC::matrix tau = inverseDynamicsLaurent(vars, M, christoffelMatrixLaurent(vars, M),
                                                   gravityLaurent(model, vars, standard));
  const int n = model.dof();
  std::vector<GiNaC::matrix> columns;  // Y_π, column by column
  GiNaC::matrix rest = tau;
  for (const GiNaC::realsymbol& p : standard.symbols) {
    GiNaC::matrix column(n, 1);
    for (int i = 0; i < n; ++i) {
      column(i, 0) = tau(i, 0).coeff(p, 1);
      rest(i, 0) -= column(i, 0) * p;
    }
    columns.push_back(column);
  }
  for (int i = 0; i < n; ++i) {
    if (!rest(i, 0).expand().is_zero())
      throw std::logic_error("tau is not linear in the parameters");
  }

  std::vector<std::vector<numeric>> a = coefficientMatrix(columns);
  const std::vector<int> pivots = reduceRows(a, columns.size());
  LinearParametrization out;
  out.Y = GiNaC::matrix(n, static_cast<unsigned>(pivots.size()));
  for (std::size_t r = 0; r < pivots.size(); ++r) {
    ex coefficient = standard.symbols[pivots[r]];
    for (std::size_t d = 0; d < columns.size(); ++d) {
      if (static_cast<int>(d) == pivots[r] || a[r][d].is_zero()) continue;
      if (!a[r][d].is_real()) throw std::logic_error("a complex dependency between real columns");
      coefficient += a[r][d] * standard.symbols[d];
    }
    const std::string k = std::to_string(r + 1);
    out.names.emplace_back(joined({"a", k}), joined({"a_{", k, "}"}));
    out.coefficients.push_back(GiNaC::factor(coefficient.subs(standard.values).expand()));
    for (int i = 0; i < n; ++i) out.Y(i, r) = toTrig(vars, columns[pivots[r]](i, 0));
  }
  return out;
}

}  // namespace taskframe::symbolic

#include "taskframe/symbolic/print.hpp"

#include <algorithm>
#include <sstream>
#include <tuple>
#include <vector>

#include "exact.hpp"

namespace taskframe::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

enum class Style { kInfix, kLatex };

std::string text(const ex& e, Style style);

/// |x| for a rational x.
std::string magnitudeText(const numeric& x, Style style) {
  const numeric a = GiNaC::abs(x);
  std::ostringstream out;
  if (a.is_integer()) {
    out << a;
  } else if (style == Style::kLatex) {
    out << "\\frac{" << a.numer() << "}{" << a.denom() << "}";
  } else {
    out << a.numer() << "/" << a.denom();
  }
  return out.str();
}

std::string parenthesized(const std::string& s, Style style) {
  return style == Style::kLatex ? joined({"\\left(", s, "\\right)"}) : joined({"(", s, ")"});
}

/// A sum's terms, split into sign and text, in their printing order.
struct Term {
  bool negative;
  std::string factors;      ///< the text without the number
  std::string coefficient;  ///< |number|, empty when 1
};

Term termOf(const ex& term, Style style);

std::vector<Term> sortedTerms(const ex& sum, Style style) {
  std::vector<Term> terms;
  for (const ex& t : sum) terms.push_back(termOf(t, style));
  std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
    return std::tie(a.negative, a.factors, a.coefficient) <
           std::tie(b.negative, b.factors, b.coefficient);
  });
  return terms;
}

std::string joinTerm(const Term& t, Style style) {
  if (t.factors.empty()) return t.coefficient.empty() ? "1" : t.coefficient;
  if (t.coefficient.empty()) return t.factors;
  return joined({t.coefficient, style == Style::kLatex ? " " : "*", t.factors});
}

std::string sumText(const ex& sum, Style style) {
  std::string out;
  for (const Term& t : sortedTerms(sum, style)) {
    out.append(t.negative ? (out.empty() ? "-" : " - ") : (out.empty() ? "" : " + "));
    out.append(joinTerm(t, style));
  }
  return out;
}

/// Whether a sum's leading term (the first by its text without the number, sign aside) is
/// negative: −(a − b) and (b − a) then print alike.
bool leadsNegative(const ex& sum, Style style) {
  const std::vector<Term> terms = sortedTerms(sum, style);
  const auto leading =
      std::min_element(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
        return std::tie(a.factors, a.coefficient) < std::tie(b.factors, b.coefficient);
      });
  return leading->negative;
}

int kindRank(const ex& f) {
  if (GiNaC::is_a<GiNaC::add>(f)) return 0;
  if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::add>(f.op(0))) return 0;
  if (GiNaC::is_a<GiNaC::function>(f)) return 2;
  return 1;
}

std::string powerText(const ex& base, const ex& exponent, Style style) {
  std::string b = text(base, style);
  if (!GiNaC::is_a<GiNaC::symbol>(base) && !GiNaC::is_a<GiNaC::function>(base)) {
    b = parenthesized(b, style);
  }
  const std::string e = text(exponent, style);
  if (style == Style::kLatex) return joined({b, "^{", e, "}"});
  if (exponent.info(GiNaC::info_flags::posint)) return joined({b, "^", e});
  return joined({b, "^(", e, ")"});
}

Term termOf(const ex& term, Style style) {
  numeric c = 1;
  std::vector<ex> factors;
  const auto take = [&](const ex& f) {
    if (GiNaC::is_a<numeric>(f)) {
      c *= GiNaC::ex_to<numeric>(f);
    } else {
      factors.push_back(f);
    }
  };
  if (GiNaC::is_a<GiNaC::mul>(term)) {
    for (const ex& f : term) take(f);
  } else {
    take(term);
  }
  // Every sum factor has a positive leading term: −(m3 + m4), −(dc3 m3 − m4) (odd powers carry
  // the sign out). The flipped sum is printed, not rebuilt into a GiNaC power: GiNaC would
  // choose the sign of an even power's base again, by its own term order.
  std::vector<std::pair<int, std::string>> texts;
  for (const ex& f : factors) {
    const bool is_power = GiNaC::is_a<GiNaC::power>(f);
    ex base = is_power ? f.op(0) : f;
    const ex exponent = is_power ? f.op(1) : ex(1);
    if (GiNaC::is_a<GiNaC::add>(base) && leadsNegative(base, style)) {
      base = (-base).expand();
      if (exponent.info(GiNaC::info_flags::odd)) c = -c;
    }
    std::string s;
    if (is_power) {
      s = powerText(base, exponent, style);
    } else if (GiNaC::is_a<GiNaC::add>(base)) {
      s = parenthesized(sumText(base, style), style);
    } else {
      s = text(base, style);
    }
    texts.emplace_back(kindRank(f), s);
  }
  std::sort(texts.begin(), texts.end());
  Term out{c.is_negative(), "", GiNaC::abs(c) == 1 ? "" : magnitudeText(c, style)};
  for (const auto& [rank, s] : texts) {
    if (!out.factors.empty()) out.factors.append(style == Style::kLatex ? " " : "*");
    out.factors.append(s);
  }
  return out;
}

std::string text(const ex& e, Style style) {
  if (GiNaC::is_a<numeric>(e)) {
    const numeric x = GiNaC::ex_to<numeric>(e);
    return joined({x.is_negative() ? "-" : "", magnitudeText(x, style)});
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    std::ostringstream out;
    if (style == Style::kLatex) {
      out << GiNaC::latex << e;
    } else {
      out << GiNaC::dflt << e;
    }
    return out.str();
  }
  if (GiNaC::is_a<GiNaC::add>(e)) return sumText(e, style);
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    return joined({style == Style::kLatex ? "\\" : "", name, "(", text(e.op(0), style), ")"});
  }
  // A product or a power: one term of a sum.
  const Term t = termOf(e, style);
  return joined({t.negative ? "-" : "", joinTerm(t, style)});
}

}  // namespace

std::string infixText(const ex& e) { return text(e, Style::kInfix); }

std::string latexText(const ex& e) { return text(e, Style::kLatex); }

}  // namespace taskframe::symbolic

#pragma once
/// @file Text of a closed form, the same on every run. (GiNaC's own printer orders the terms of
/// a sum by hash values that depend on where objects sit in memory, so two runs can print one
/// expression in two orders.) Here the terms of a sum are sorted by their text, positive terms
/// first, factors by kind (numbers, sums, symbols and powers, functions), and every sum inside a
/// product has a positive leading term (the first by its text): `q3 - q2`, `-(m3 + m4)`.

#include <ginac/ginac.h>

#include <string>

namespace taskframe::symbolic {

/// The usual infix syntax: + - * / ^, sin, cos, exact numbers (981/100), the symbols' names.
std::string infixText(const GiNaC::ex& e);

/// LaTeX for a document: \frac, ^{…}, \sin, \cos, the symbols' TeX names.
std::string latexText(const GiNaC::ex& e);

}  // namespace taskframe::symbolic

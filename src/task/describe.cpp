#include "taskframe/task/describe.hpp"

#include <sstream>

namespace taskframe::task {

std::string formatNumber(double value) {
  std::ostringstream os;
  os.precision(12);
  os << value;
  return os.str();
}

std::string describe(const ErrorBound& bound) {
  if (bound.relative == 0) return formatNumber(bound.at_least);
  std::string text = formatNumber(bound.relative * 100) + " % of |reference|";
  if (bound.at_least > 0) text += ", at least " + formatNumber(bound.at_least);
  return text;
}

namespace {
std::string describe(const TimeFunction& f) {
  using T = TimeFunction::Type;
  const std::string from = f.start > 0 ? " from t = " + formatNumber(f.start) + " s" : "";
  switch (f.type) {
    case T::kConstant:
      return formatNumber(f.value);
    case T::kPathSpeed:
      return "path-speed";
    case T::kRamp:
      return "ramp " + formatNumber(f.from) + " → " + formatNumber(f.to) + " over " +
             formatNumber(f.duration) + " s" + from;
    case T::kTrapezoid:
      return "trapezoid 0 → " + formatNumber(f.to) + " (accel " + formatNumber(f.accel) + ")" +
             (f.duration > 0 ? " and back over " + formatNumber(f.duration) + " s" : "") + from;
    case T::kSinusoid:
      return formatNumber(f.offset) + " + " + formatNumber(f.amplitude) + " sin(2π·" +
             formatNumber(f.frequency) + " Hz·t" +
             (f.phase != 0 ? " + " + formatNumber(f.phase) : "") + ")" + from;
  }
  return "?";
}
}  // namespace

std::string describe(const Reference& r) {
  if (r.pieces.size() == 1) return describe(r.pieces.front());
  std::string out = "piecewise:";
  for (size_t i = 0; i < r.pieces.size(); ++i) {
    out += (i ? "; " : " ") + std::string("from ") + formatNumber(r.piece_start[i]) + " s " +
           describe(r.pieces[i]);
  }
  return out;
}

std::string describe(const Condition& c) {
  using T = Condition::Type;
  switch (c.type) {
    case T::kBelow:
    case T::kAbove:
      return std::string(quantityName(c.quantity.quantity, c.quantity.axis)) +
             (c.type == T::kBelow ? " < " : " > ") + formatNumber(c.threshold);
    case T::kPathEnd:
      return "path end";
    case T::kTime:
      return "time ≥ " + formatNumber(c.threshold) + " s";
    case T::kAny:
    case T::kAll: {
      std::string out = c.type == T::kAny ? "any(" : "all(";
      for (size_t i = 0; i < c.children.size(); ++i) {
        out += (i ? ", " : "") + describe(c.children[i]);
      }
      return out + ")";
    }
  }
  return "?";
}

}  // namespace taskframe::task

#pragma once
/// @file Checks that the Bullet library linked in is the double-precision build the headers
/// were compiled for (docs/bullet-notes.md: a mismatch gives garbage or a crash, not an error).

#include <string>

namespace taskframe::sim {

/// True when an out-of-line virtual call into the library returns the exact double result.
bool bulletLibraryIsDoublePrecision();

/// Throws std::runtime_error with an explanation when the check fails. Every scene calls it.
void requireDoublePrecisionBullet();

}  // namespace taskframe::sim

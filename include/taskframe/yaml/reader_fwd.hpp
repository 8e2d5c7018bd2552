#pragma once
/// @file Forward declarations for the readers' signatures, so that a header declaring a reader
/// does not pull yaml-cpp in. Include taskframe/yaml/reader.hpp (which includes yaml-cpp) to build
/// a Reader; every reader also takes a file path.

namespace YAML {
class Node;  // declared the same way by yaml-cpp's own headers (parser.h, null.h)
}  // namespace YAML

namespace taskframe::yaml {
class Reader;
}  // namespace taskframe::yaml

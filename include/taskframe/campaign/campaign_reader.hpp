#pragma once
/// @file Reads a `kind: campaign` file with yaml::Reader; every mistake is a yaml::SpecError at its
/// line and column. What needs the base file's language (does a key path exist, does a range
/// cross a bound) is checked by the caller, which knows the task kinds.

#include <filesystem>

#include "taskframe/campaign/campaign.hpp"
#include "taskframe/yaml/reader_fwd.hpp"

namespace taskframe::campaign {

/// Reads and validates the campaign whose map is `reader.root()`.
Campaign readCampaign(const yaml::Reader& reader);
/// The same for the campaign file `file`.
Campaign readCampaign(const std::filesystem::path& file);

}  // namespace taskframe::campaign

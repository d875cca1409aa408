#pragma once
// Where a driver writes its results; checked up front so a long run does not
// fail at the very end because the directory is missing or read-only.
#include <filesystem>
#include <string>

namespace cdrheo::app {

// out empty -> "out/<default_name>" relative to the current directory.
// Creates the directories and proves writability with a probe file; throws
// cdrheo::Error("output directory '<dir>' is not writable: <reason>").
std::filesystem::path prepare_output_dir(const std::string& out, const std::string& default_name);

}  // namespace cdrheo::app

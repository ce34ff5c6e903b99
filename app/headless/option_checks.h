#pragma once
// Checks of a command line as a whole, before any work: which options each mode reads (the one
// table of them), and whether an output would overwrite one of the run's own inputs.
#include "phong/core/scene_inputs.h"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

enum class RunMode { Window, Replay, Render, Bench, Lobe, Fit, FitMeasured, ListMeasured, ExportMaterial, ExportScene };

std::string_view modeOption(RunMode mode); // "--replay", ... ("the window" for Window)

// Whether `option` ("--split") means anything to `mode`. Options every mode reads are in no row.
bool modeReadsOption(RunMode mode, std::string_view option);

// outputIsAnInput, the check of an output against the run's input files, is core's
// (phong/core/scene_inputs.h), which the exports also use against every file a scene reads.

// The file an --preset or --compare value names: FILE, or the FILE of ID=FILE.
std::filesystem::path presetOptionFile(const std::string& option);

} // namespace phong

#pragma once
// Checks of a command line as a whole, before any work: which options each mode reads (the one
// table of them), and whether an output would overwrite one of the run's own inputs.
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

// The first of `inputs` that is the same file as `output` (by device and inode, so a link or
// another spelling of the path is caught too), or nothing. Inputs that do not exist are skipped.
std::optional<std::filesystem::path> outputIsAnInput(const std::filesystem::path& output,
                                                      std::span<const std::filesystem::path> inputs);

// The file an --preset or --compare value names: FILE, or the FILE of ID=FILE.
std::filesystem::path presetOptionFile(const std::string& option);

} // namespace phong

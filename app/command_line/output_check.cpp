// The check of a command line's output against its inputs, before any command runs.
#include "command_line.h"

#include "option_checks.h"

#include "phong/core/input_file.h"
#include "phong/core/measured_library.h"
#include "phong/core/obj_export.h"

#include <iostream>

namespace phong {

bool outputOverwritesAnInput(const CommandLine& c) {
    const SceneArgs& s = c.scene;
    std::vector<std::filesystem::path> inputs{s.model, s.sceneSession, c.fit.reference, c.fit.mask, c.replay.session, c.measured.nganFits};
    for (const std::string& source : {c.measured.fitMeasured, c.render.measured})
        if (isMerlFile(source)) inputs.push_back(source);
    for (const std::string& preset : s.presets) inputs.push_back(presetOptionFile(preset));
    if (!c.render.compare.empty()) inputs.push_back(presetOptionFile(c.render.compare));
    if (!s.lightsRig.empty()) inputs.push_back(s.lightsRig);
    const bool exporting = !c.exportScene.out.empty();
    const std::filesystem::path output = exporting ? std::filesystem::path(c.exportScene.out) : std::filesystem::path(c.out);
    // An export writes a second file beside the first: that one must not be an input either.
    std::vector<std::filesystem::path> outputs{output};
    if (exporting)
        outputs.push_back(lowerExtension(output) == ".obj" ? objMtlPath(output) : std::filesystem::path(output).replace_extension(".bin"));
    for (const std::filesystem::path& each : outputs)
        if (const std::optional<std::filesystem::path> input = outputIsAnInput(each, inputs)) {
            std::cerr << "phong-editor: " << (exporting ? "--export " : "--out ") << quote(each.string()) << " is "
                      << quote(input->string()) << ", an input of this run; choose another output\n";
            return true;
        }
    return false;
}

} // namespace phong

// The shipped networks and MERL files by name, tabulated once (measured_library.h).
#include "phong/core/measured_library.h"

#include "phong/core/diagnostics.h"
#include "phong/data/shipped_files.h"

#include <algorithm>

namespace phong {
namespace {

constexpr std::string_view kNetworksFile = "measured/merl-nbrdf.json";

std::map<std::string, NeuralBrdf, std::less<>> shippedNetworks() {
    const data::ShippedFile* file = data::shippedFile(kNetworksFile);
    if (!file) throw InputError("data/" + std::string(kNetworksFile) + ": not built into this program");
    return parseNeuralBrdfs(file->contents(), "data/" + std::string(kNetworksFile));
}

} // namespace

bool isMerlFile(std::string_view source) {
    constexpr std::string_view kExtension = ".binary";
    return source.size() > kExtension.size() && source.substr(source.size() - kExtension.size()) == kExtension;
}

const std::vector<std::string>& shippedMeasuredNames() {
    // Immutable once made: the embedded file does not change while the program runs.
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const auto& [name, network] : shippedNetworks()) out.push_back(name);
        return out;
    }();
    return names;
}

Material measuredMaterial(Material material, std::string source, const MerlTable& table) {
    const SplitReflectance ambient = splitReflectance(directionalAlbedo(table, 0.0));
    material.measured = std::move(source);
    material.Oa = ambient.colour;
    material.ka = ambient.coefficient;
    return material;
}

std::shared_ptr<const MerlTable> MeasuredLibrary::table(std::string_view source) {
    if (const auto it = tables_.find(source); it != tables_.end()) return it->second;
    std::shared_ptr<const MerlTable> made;
    if (isMerlFile(source)) {
        made = std::make_shared<const MerlTable>(readMerlBinary(std::filesystem::path(source)));
    } else {
        if (networks_.empty()) networks_ = shippedNetworks();
        const auto it = networks_.find(source);
        if (it == networks_.end())
            throw InputError("no shipped measured material is called \"" + printable(source, 64) +
                             "\" (--list-measured names the 100; a MERL file's name ends in .binary)");
        made = std::make_shared<const MerlTable>(tabulate(it->second));
    }
    tables_.emplace(std::string(source), made);
    return made;
}

} // namespace phong
